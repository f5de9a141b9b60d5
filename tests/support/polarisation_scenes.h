// Scenes that more than one test file renders to check polarisation.
#pragma once

#include <string>

namespace spectrace::support {

// A camera looking up (+y) through a polariser sheet (axis at `axis_deg` from z towards x; or a
// clear sheet) into a right-angle prism of index 1.5: its ray enters the hypotenuse at normal
// incidence, is totally reflected by both legs at 45 degrees, leaves downwards beside where it
// came in, and meets a second sheet at 45 degrees between the s axis (z) and the p axis (x) in
// front of an emitter: the light the camera sees starts linearly polarised at 45 degrees. Whitted
// (no roulette, the interfaces split; max_depth 6 leaves out the light reflected back inside at
// the hypotenuse, a 0.2 % part that goes round again): the image is linear in what the sheets pass.
std::string rhomb_scene(double axis_deg, bool clear);

}  // namespace spectrace::support
