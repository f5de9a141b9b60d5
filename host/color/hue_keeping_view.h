// The hue-keeping view: the ACES 1.0 SDR tone curve applied to luminance alone, the colour's
// Oklab hue kept exactly, and its chroma compressed smoothly into the display's gamut at that
// lightness. Per-channel tone curves and clips turn a 470 nm line lavender (its hue off by up to
// 60 degrees); this view shows it as the blue it is, as saturated as the display allows.
//
// The view is a 3D LUT that OpenColorIO 2.1 reads. spectrace.ocio declares each such view
// transform as a group [a log shaper, FileTransform "spectrace-hue-keeping-*.cube", a matrix from
// the display's linear RGB to XYZ]; the LUT is computed here, from the config's own shaper, tone
// curve and matrix, put in place of the FileTransform in the embedded config when a view uses it,
// and written out
// beside the config by `spectrace colors --write-config`.
#pragma once

#include <string>
#include <vector>

#include <OpenColorIO/OpenColorIO.h>

namespace spectrace {

// A LUT's file name and contents: size^3 RGB triplets, red varying fastest (the .cube order).
struct HueKeepingLut {
    std::string file;  // e.g. "spectrace-hue-keeping-rec709.cube"
    int size = 0;
    std::vector<float> rgb;
};

// Every hue-keeping LUT the config's view transforms name, computed.
std::vector<HueKeepingLut> hue_keeping_luts(const OCIO_NAMESPACE::ConstConfigRcPtr& config);

// The config with the named view transform's FileTransform replaced by its LUT, held in memory
// (~0.15 s per LUT, so made only for the view a render uses); the config itself where that view
// transform is not a hue-keeping placeholder (or has its LUT already), or, with
// only_where_missing, where the config's search path finds the LUT's file.
OCIO_NAMESPACE::ConstConfigRcPtr with_hue_keeping_lut(const OCIO_NAMESPACE::ConstConfigRcPtr& config,
                                                      const std::string& view_transform, bool only_where_missing);

// The LUT as a .cube file's text (Adobe/Resolve format: LUT_3D_SIZE, red fastest).
std::string cube_text(const HueKeepingLut& lut);

}  // namespace spectrace
