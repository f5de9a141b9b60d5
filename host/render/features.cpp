#include "render/features.h"

#include <algorithm>

#include <fmt/format.h>

#include "render/wavelength_lanes.h"
#include "scene/polarisation_reader.h"

namespace spectrace {

namespace {

struct Flag {
    const char* name;
    const char* define;
    bool Features::*member;
};

// The single list of feature flags: names for people, defines for the kernel.
constexpr Flag kFlags[] = {
    {"sphere", "ST_HAS_SPHERE", &Features::sphere},
    {"plane", "ST_HAS_PLANE", &Features::plane},
    {"rectangle", "ST_HAS_RECTANGLE", &Features::rectangle},
    {"convex", "ST_HAS_CONVEX", &Features::convex},
    {"mesh", "ST_HAS_MESH", &Features::mesh},
    {"phong", "ST_HAS_PHONG", &Features::phong},
    {"lambert", "ST_HAS_LAMBERT", &Features::lambert},
    {"mirror", "ST_HAS_MIRROR", &Features::mirror},
    {"conductor", "ST_HAS_CONDUCTOR", &Features::conductor},
    {"coating", "ST_HAS_COATING", &Features::coating},
    {"dielectric", "ST_HAS_DIELECTRIC", &Features::dielectric},
    {"emissive", "ST_HAS_EMISSIVE", &Features::emissive},
    {"checker", "ST_HAS_CHECKER", &Features::checker},
    {"glossy", "ST_HAS_GLOSSY", &Features::glossy},
    {"retroreflective", "ST_HAS_RETROREFLECTIVE", &Features::retroreflective},
    {"thin_sheet", "ST_HAS_THIN_SHEET", &Features::thin_sheet},
    {"specular_transmission", "ST_HAS_SPECULAR_TRANSMISSION", &Features::specular_transmission},
    {"dispersion", "ST_HAS_DISPERSION", &Features::dispersion},
    {"attenuation", "ST_HAS_ATTENUATION", &Features::attenuation},
    {"point_light", "ST_HAS_POINT_LIGHT", &Features::point_light},
    {"beam_light", "ST_HAS_BEAM_LIGHT", &Features::beam_light},
    {"ambient", "ST_HAS_AMBIENT", &Features::ambient},
    {"background", "ST_HAS_BACKGROUND", &Features::background},
    {"environment", "ST_HAS_ENVIRONMENT", &Features::environment},
    {"textures", "ST_HAS_TEXTURES", &Features::textures},
    {"polarisation", "ST_HAS_POLARISATION", &Features::polarisation},
    {"polariser", "ST_HAS_POLARISER", &Features::polariser},
    {"polarised_output", "ST_POLARISED_OUTPUT", &Features::polarised_output},
    {"photon_merging", "ST_PHOTON_MERGING", &Features::photon_merging},
};

}  // namespace

Features Features::generic(int lane_groups, bool fp64) {
    Features f;
    for (const auto& flag : kFlags) f.*flag.member = true;
    f.polarisation = f.polariser = f.polarised_output = false;  // the scene's (plan_kernels)
    f.photon_merging = false;                                   // the plan's
    f.lane_groups = lane_groups;
    f.fp64 = fp64;
    return f;
}

int Features::branch_stack() const {
    const bool sampled = integrator == Integrator::Path || integrator == Integrator::Light;
    return sampled ? 1 : 24;
}

std::string Features::build_options() const {
    // -cl-std=CL1.2 only: never the fast-relaxed-math or finite-math-only options, which break the
    // NaN checks and the accuracy the tests demand.
    std::string o = "-cl-std=CL1.2";
    o += fmt::format(" -DST_LANE_GROUPS={} -DST_LANE_WIDTH={}", lane_groups, lane_width);
    if (fp64) o += " -DST_FP64";
    if (hybrid) o += " -DST_HYBRID";
    if (sppm) o += " -DST_SPPM";
    if (hero && dispersion) o += " -DST_DISPERSION_HERO";
    if (packets()) o += " -DST_PACKETS";
    o += fmt::format(" -DST_BRANCH_STACK={}", branch_stack());
    if (packet_stack() > 0) o += fmt::format(" -DST_PACKET_STACK={}", packet_stack());
    if (packets()) o += fmt::format(" -DST_RAYS_ALONE={}", rays_alone);
    for (const auto& flag : kFlags)
        if (this->*flag.member) o += std::string(" -D") + flag.define;
    return o;
}

std::vector<std::string> Features::names() const {
    std::vector<std::string> out;
    for (const auto& flag : kFlags)
        if (this->*flag.member) out.emplace_back(flag.name);
    if (fp64) out.emplace_back("fp64");
    if (hero && dispersion) out.emplace_back("dispersion hero");
    static const char* const kNames[] = {"integrator whitted", "integrator path", "integrator light", "integrator hybrid",
                                         "integrator sppm"};
    out.emplace_back(kNames[static_cast<int>(integrator)]);
    return out;
}

bool is_dispersive(const Scene& scene, const Material& m) {
    const auto* d = m.as<DielectricMaterial>();
    return d && (!scene.media[static_cast<std::size_t>(d->inside)].ior.is_constant() ||
                 !scene.media[static_cast<std::size_t>(d->outside)].ior.is_constant());
}

namespace {

// The first shape's material of kind T, or null.
template <typename T>
const Material* first_shape_material(const Scene& scene) {
    for (const auto& s : scene.shapes) {
        const Material& m = scene.materials[static_cast<std::size_t>(s.material)];
        if (m.is<T>()) return &m;
    }
    return nullptr;
}

}  // namespace

std::string polarisation_reason(const Scene& scene) {
    switch (scene.render.polarisation) {
        case PolarisationMode::On: return "render.polarisation is \"on\"";
        case PolarisationMode::Off: return "";
        case PolarisationMode::Auto: break;
    }
    if (std::string needed = polarisation_needed_by(scene); !needed.empty()) return needed;
    if (const Material* m = first_shape_material<DielectricMaterial>(scene))
        return fmt::format("light crosses two or more interfaces (dielectric \"{}\": into it and out)", m->name);
    int mirrors = 0;
    for (const auto& s : scene.shapes) mirrors += scene.materials[static_cast<std::size_t>(s.material)].is<MirrorMaterial>();
    if (mirrors >= 2) return fmt::format("specular chains can meet two or more mirrors ({} shapes)", mirrors);
    return "";
}

Features analyse_features(const Scene& scene, bool fp64) {
    Features f;
    for (const auto& s : scene.shapes) {
        f.sphere |= s.kind == ShapeKind::Sphere;
        f.plane |= s.kind == ShapeKind::Plane;
        f.rectangle |= s.kind == ShapeKind::Rectangle;
        f.convex |= s.kind == ShapeKind::Convex;
        f.mesh |= s.kind == ShapeKind::Mesh;
        const Material& m = scene.materials[static_cast<std::size_t>(s.material)];
        f.phong |= m.is<PhongMaterial>();
        f.lambert |= m.is<LambertMaterial>();
        if (const auto* mirror = m.as<MirrorMaterial>()) {
            f.mirror = true;
            f.conductor |= mirror->conductor.has_value();
            f.coating |= mirror->conductor && mirror->conductor->coating;
        }
        f.emissive |= m.is<EmissiveMaterial>();
        f.checker |= m.is<CheckerMaterial>();
        f.textures |= uses_texture(m);
        f.glossy |= m.is<GlossyMaterial>();
        f.retroreflective |= m.is<RetroreflectiveMaterial>();
        if (const auto* t = m.as<ThinSheetMaterial>()) {
            f.thin_sheet = true;
            f.specular_transmission |= t->specular_transmittance.has_value();
        }
        f.polariser |= m.is<PolariserMaterial>();
        if (const auto* d = m.as<DielectricMaterial>()) {
            f.dielectric = true;
            f.coating |= d->coating.has_value();
            f.dispersion |= is_dispersive(scene, m);
            for (int medium : {d->inside, d->outside})
                f.attenuation |= scene.media[static_cast<std::size_t>(medium)].attenuation.has_value();
        }
    }
    f.attenuation |= scene.media[static_cast<std::size_t>(scene.scene_medium)].attenuation.has_value();
    f.polarisation = !polarisation_reason(scene).empty();
    f.polarised_output = scene.render.polarised_output;
    f.specular_transmission |= f.polariser;  // shadow rays and camera links cross it
    // A light or an ambient term only matters when something can reflect it.
    const bool shaded = f.phong || f.lambert || f.checker || f.glossy || f.retroreflective || f.thin_sheet;
    f.point_light = shaded && !scene.point_lights.empty();
    // Light tracing starts at the lights, so they matter whatever the surfaces.
    if (scene.render.integrator == Integrator::Light || splits_path_space(scene.render.integrator))
        f.point_light = !scene.point_lights.empty();
    f.beam_light = !scene.beam_lights.empty();
    // The ambient term belongs to whitted's Phong model; the path integrator's environment is the background.
    f.ambient = shaded && scene.ambient && !scene.ambient->is_zero() && scene.render.integrator == Integrator::Whitted;
    f.background = scene.background && !scene.background->is_zero();
    f.environment = f.background && scene.environment.has_value();
    f.integrator = scene.render.integrator;
    for (const auto& m : scene.materials) f.emissive |= m.emission() != nullptr;
    f.lane_groups = active_bins(scene).lane_groups();
    f.fp64 = fp64;
    return f;
}

}  // namespace spectrace
