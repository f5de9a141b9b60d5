#include "render/features.h"

#include <fmt/format.h>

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
    {"phong", "ST_HAS_PHONG", &Features::phong},
    {"lambert", "ST_HAS_LAMBERT", &Features::lambert},
    {"mirror", "ST_HAS_MIRROR", &Features::mirror},
    {"point_light", "ST_HAS_POINT_LIGHT", &Features::point_light},
    {"ambient", "ST_HAS_AMBIENT", &Features::ambient},
    {"background", "ST_HAS_BACKGROUND", &Features::background},
};

}  // namespace

Features Features::generic(int lane_groups, bool fp64) {
    Features f;
    for (const auto& flag : kFlags) f.*flag.member = true;
    f.lane_groups = lane_groups;
    f.fp64 = fp64;
    return f;
}

std::string Features::build_options() const {
    // -cl-std=CL1.2 only: never -cl-fast-relaxed-math or -cl-finite-math-only, which break the
    // NaN checks and the accuracy the tests demand.
    std::string o = "-cl-std=CL1.2";
    o += fmt::format(" -DST_LANE_GROUPS={}", lane_groups);
    if (fp64) o += " -DST_FP64";
    for (const auto& flag : kFlags)
        if (this->*flag.member) o += std::string(" -D") + flag.define;
    return o;
}

std::vector<std::string> Features::names() const {
    std::vector<std::string> out;
    for (const auto& flag : kFlags)
        if (this->*flag.member) out.emplace_back(flag.name);
    if (fp64) out.emplace_back("fp64");
    return out;
}

std::string Features::entry_file() const { return "whitted.cl"; }
std::string Features::kernel_name() const { return "render_whitted"; }

Features analyse_features(const Scene& scene, bool fp64) {
    Features f;
    for (const auto& s : scene.shapes) {
        f.sphere |= s.kind == ShapeKind::Sphere;
        f.plane |= s.kind == ShapeKind::Plane;
        f.rectangle |= s.kind == ShapeKind::Rectangle;
        const auto kind = scene.materials[static_cast<std::size_t>(s.material)].kind;
        f.phong |= kind == MaterialKind::Phong;
        f.lambert |= kind == MaterialKind::Lambert;
        f.mirror |= kind == MaterialKind::Mirror;
    }
    // A light or an ambient term only matters when something can reflect it.
    const bool shaded = f.phong || f.lambert;
    f.point_light = shaded && !scene.point_lights.empty();
    f.ambient = shaded && scene.ambient && !scene.ambient->is_zero();
    f.background = scene.background && !scene.background->is_zero();
    f.integrator = scene.render.integrator;
    f.lane_groups = (scene.spectral.bins + 15) / 16;
    f.fp64 = fp64;
    return f;
}

}  // namespace spectrace
