// What a render builds and runs, decided once from the scene and the flags: the traced wavelength
// lanes, the scene's kernel features, and the integrator's parts (one kernel each; hybrid has a
// path part and a light part, each only where it owns some light). `spectrace render`,
// `spectrace check` and `--verbose` all read this one plan.
#pragma once

#include <string>
#include <vector>

#include "render/features.h"
#include "scene/scene.h"
#include "render/wavelength_lanes.h"

namespace spectrace {

struct PlanFlags {
    bool generic = false;  // build every feature in (--generic)
    bool fp64 = false;     // build in double precision (--fp64)
    int lane_width = 16;   // 16 (float16 lanes) or 1 (scalar: what the benchmarks compare with)
    int rays_alone = Features::kRaysAlone;  // Features::rays_alone (tests compare with 0)
};

// One kernel of the plan.
struct KernelPart {
    Features features;    // the plan's, with this part's integrator (whitted, path or light)
    std::string options;  // the OpenCL build options
    bool splats() const { return features.integrator == Integrator::Light; }  // light tracing
    std::string entry_file() const;   // e.g. "path.cl"
    std::string kernel_name() const;  // e.g. "render_path"
};

struct KernelPlan {
    WavelengthLanes bins{380, 780, 16};  // the traced lanes
    Features features;                // the scene's, integrator included (hybrid stays hybrid)
    std::vector<KernelPart> parts;

    bool light_tracing() const;
    // Every part's options, joined by " ; ".
    std::string options() const;
};

KernelPlan plan_kernels(const Scene& scene, const PlanFlags& flags = {});

// Whether a camera path can find any light: a point light (by next-event estimation), an emitting
// surface or the background. Beams are the light tracer's alone.
bool camera_paths_find_light(const Scene& scene);
// Whether the hybrid integrator's light tracer owns any light (kernels/light.cl): a beam's, or a
// point light's or the environment map's whose first bend is a mirror or a dielectric.
bool light_tracer_owns_light(const Scene& scene);

// Whether hybrid's parts merge photons: where the light part owns light and the camera may see a
// mirror or a dielectric (camera_may_see), through which a camera path could see a scattering
// surface (and "merging" is not off). sppm merges wherever its light part owns light.
bool photon_merging_runs(const Scene& scene);
// Why not, for `check` ("" where it runs).
std::string photon_merging_off_reason(const Scene& scene);

// What a part of the hybrid integrator owns of the scene's light, for `check` and `-v`: the
// light part's lights by index, the path part's kinds of light.
std::string hybrid_part_owns(const Scene& scene, Integrator part);
// Whether it can own some of this point or spot light's: whether the light's cone reaches a
// mirror or a dielectric at all (scene/shape_bounds.h). A spot that lights only diffuse surfaces
// is the path tracer's alone.
bool light_part_owns_light_of(const Scene& scene, const PointLight& light);

// What the scene's integrator cannot see of its light, as a warning that says why and which
// integrator to use ("" when it sees all of it): beams under whitted or path (a delta in
// direction: no camera path meets one), a background or ambient light under the light tracer
// (it starts particles at lights and surfaces only).
std::string unseen_light_warning(const Scene& scene);

}  // namespace spectrace
