// What a scene needs from the kernel. The kernel is compiled with exactly these features (as -D
// options), so code for shapes, materials and lights a scene lacks is left out; the same scene
// always gives the same option string.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"

namespace spectrace {

struct Features {
    bool sphere = false, plane = false, rectangle = false, convex = false, mesh = false;
    bool phong = false, lambert = false, mirror = false, dielectric = false, emissive = false, checker = false;
    bool conductor = false;  // a mirror whose reflectance is Fresnel of a complex index (a metal)
    bool coating = false;    // a thin film on a dielectric or a conductor
    bool glossy = false;
    bool retroreflective = false;
    bool thin_sheet = false;  // diffuse and mixed transmission
    bool specular_transmission = false;  // mixed transmission: shadow rays and camera links cross it
    bool point_light = false, beam_light = false, ambient = false, background = false;
    bool environment = false;  // the background is an image (kernels/environment.cl)
    bool textures = false;     // a surface's reflectance or transmittance is an image (kernels/texture.cl)
    bool dispersion = false;   // some dielectric's relative index varies with wavelength
    bool attenuation = false;  // some medium absorbs
    // Stokes states along the paths (kernels/polarisation.cl), where polarisation_reason says so;
    // a polariser sheet (which needs them). Not part of --generic: they change the physics, not
    // only the code compiled, so the generic kernel keeps the scene's.
    bool polarisation = false, polariser = false;
    bool polarised_output = false;  // camera paths measure S1..S3 too (RenderSettings::polarised_output)
    Integrator integrator = Integrator::Whitted;
    int lane_groups = 1;   // of the active bins (see active_bins)
    int lane_width = 16;   // lanes per group: 16 (float16), or 1 to measure what the lanes cost
    bool fp64 = false;
    bool hybrid = false;  // this kernel is one part of the hybrid integrator (a share of path space)
    bool hero = false;    // with dispersion: the hero-wavelength baseline instead of packets
    bool photon_merging = false;  // hybrid's parts merge photons (the plan's choice, kernel_plan.cpp)
    bool sppm = false;            // ... in place of the light part's camera links, at every visible point
    // Packets (path and light): the live rays at or below which the last of a packet's rays go on
    // one at a time (ST_RAYS_ALONE, kernels/packet.cl); 0 traces packets to their last ray's end.
    static constexpr int kRaysAlone = 4;
    int rays_alone = kRaysAlone;

    // Every feature on: the generic kernel, for comparison (--generic).
    static Features generic(int lane_groups, bool fp64);

    // A dispersive split's lanes go on as a packet (-DST_PACKETS, kernels/ray_width.cl).
    bool packets() const { return dispersion && lane_width == 16 && !hero; }
    // The branch stack's size (ST_BRANCH_STACK): whitted waits a reflected branch at every
    // dielectric; path and light hold one branch, the first, or the reflection a packet split
    // leaves (the split's branch has ended, and its packet never splits again).
    int branch_stack() const;
    // Whitted's stack of reflected packets (ST_PACKET_STACK), 0 where there are none.
    int packet_stack() const { return integrator == Integrator::Whitted && packets() ? 8 : 0; }

    // The OpenCL compiler options, in a fixed order.
    std::string build_options() const;
    // The feature names that are on, e.g. {"sphere", "phong", "point_light"}.
    std::vector<std::string> names() const;
};

Features analyse_features(const Scene& scene, bool fp64 = false);

// Why the kernels track polarisation for this scene (render.polarisation "auto"): a polariser, a
// polarised beam, or specular chains that meet two or more interfaces (where the s and p parts
// of one face change what the next reflects); empty where nothing needs it. "on" and "off" say so.
std::string polarisation_reason(const Scene& scene);

// A dielectric whose inside or outside index varies with wavelength: its lanes refract apart.
bool is_dispersive(const Scene& scene, const Material& m);

}  // namespace spectrace
