#include "render/kernel_plan.h"

#include <algorithm>

#include <fmt/format.h>

#include "scene/shape_bounds.h"

namespace spectrace {

std::string KernelPart::entry_file() const {
    static const char* const kFiles[] = {"whitted.cl", "path.cl", "light.cl"};
    return kFiles[static_cast<int>(features.integrator)];
}

std::string KernelPart::kernel_name() const {
    static const char* const kKernels[] = {"render_whitted", "render_path", "render_light"};
    return kKernels[static_cast<int>(features.integrator)];
}

bool KernelPlan::light_tracing() const {
    return std::any_of(parts.begin(), parts.end(), [](const KernelPart& p) { return p.splats(); });
}

std::string KernelPlan::options() const {
    std::string out;
    for (const KernelPart& p : parts) out += (out.empty() ? "" : " ; ") + p.options;
    return out;
}

bool camera_paths_find_light(const Scene& scene) {
    if (!scene.point_lights.empty() || (scene.background && !scene.background->is_zero())) return true;
    for (const auto& shape : scene.shapes) {
        const Material& m = scene.materials[static_cast<std::size_t>(shape.material)];
        if (m.emission()) return true;
    }
    return false;
}

bool light_part_owns_light_of(const Scene& scene, const PointLight& light) {
    for (const auto& shape : scene.shapes) {
        const Material& m = scene.materials[static_cast<std::size_t>(shape.material)];
        if ((m.is<MirrorMaterial>() || m.is<DielectricMaterial>()) && light_can_reach(light, shape)) return true;
    }
    return false;
}

bool light_tracer_owns_light(const Scene& scene) {
    if (!scene.beam_lights.empty() || environment_particles(scene)) return true;
    return std::any_of(scene.point_lights.begin(), scene.point_lights.end(),
                       [&](const PointLight& l) { return light_part_owns_light_of(scene, l); });
}

std::string photon_merging_off_reason(const Scene& scene) {
    if (!splits_path_space(scene.render.integrator)) return "the integrator has no light part (hybrid and sppm have one)";
    if (!light_tracer_owns_light(scene))
        return "the light part owns no light (no beam, or point or spot light whose light can bend first at a mirror or glass)";
    if (scene.render.integrator == Integrator::Sppm) return "";  // merging is all its light part does
    if (!scene.render.photon_merging)
        return "render.merging is \"off\": the light part's light seen through a mirror or glass (L S+ ... D S+ E) is left out";
    const bool bends_in_view = std::any_of(scene.shapes.begin(), scene.shapes.end(), [&](const Shape& s) {
        const Material& m = scene.materials[static_cast<std::size_t>(s.material)];
        return (m.is<MirrorMaterial>() || m.is<DielectricMaterial>()) && camera_may_see(scene, s);
    });
    return bends_in_view ? "" : "no mirror or glass is in the camera's view: no camera path bends before it scatters";
}

bool photon_merging_runs(const Scene& scene) { return photon_merging_off_reason(scene).empty(); }

std::string hybrid_part_owns(const Scene& scene, Integrator part) {
    std::vector<std::string> owned;
    if (part == Integrator::Light) {
        if (const std::size_t n = scene.beam_lights.size(); n > 0)
            owned.push_back(n == 1 ? std::string("all of the beam's light") : fmt::format("all of the {} beams' light", n));
        std::string points;
        int count = 0;
        for (std::size_t i = 0; i < scene.point_lights.size(); ++i)
            if (light_part_owns_light_of(scene, scene.point_lights[i])) points += fmt::format("{}{}", count++ ? ", " : "", i);
        if (count > 0)
            owned.push_back(fmt::format("the light of point light{} {} (counting the point and spot lights in /lights) whose first bend is a mirror or glass",
                                        count > 1 ? "s" : "", points));
        if (const auto e = environment_particles(scene))
            owned.push_back(fmt::format("the environment map's light whose first bend is a mirror or glass (particles through a "
                                        "sphere of radius {:.4g} about ({:.4g}, {:.4g}, {:.4g}))",
                                        e->target.radius, e->target.centre.x, e->target.centre.y, e->target.centre.z));
        if (scene.render.integrator == Integrator::Sppm)
            owned.push_back("as photons where it scatters, for the path part to gather (no camera links)");
    } else {
        owned.push_back("the rest: emitting surfaces, point lights' direct light (next-event estimation), the background");
        if (environment_particles(scene)) owned.back() += " (the map's light but what bends first at a mirror or glass)";
        const std::string radius = fmt::format("{:g}", scene.render.merge_radius_pixels);
        const bool merging = photon_merging_runs(scene);
        if (merging && scene.render.integrator == Integrator::Sppm)
            owned.push_back("with the light part's photons, all of the light part's light, gathered where a camera path first "
                            "scatters (photon merging, whose radius shrinks from " + radius + " pixels' footprint)");
        else if (merging)
            owned.push_back("with the light part's photons, the light part's light seen through a mirror or glass (L S+ ... D S+ E: "
                            "photon merging, whose radius shrinks from " + radius + " pixels' footprint)");
    }
    std::string out;
    for (const auto& o : owned) out += (out.empty() ? "" : "; ") + o;
    return out;
}

std::string unseen_light_warning(const Scene& scene) {
    const Integrator i = scene.render.integrator;
    if ((i == Integrator::Whitted || i == Integrator::Path) && !scene.beam_lights.empty()) {
        const char* name = i == Integrator::Whitted ? "whitted" : "path";
        return camera_paths_find_light(scene)
                   ? fmt::format("the scene's beams are collimated: no camera path of the {} integrator can reach one, so their light is "
                                 "missing from the image; render with --integrator hybrid (or light)", name)
                   : fmt::format("the scene is lit only by beams, which are collimated: no camera path of the {} integrator can reach one, "
                                 "so the image will be black; render with --integrator hybrid (or light)", name);
    }
    const bool sky = (scene.background && !scene.background->is_zero()) || (scene.ambient && !scene.ambient->is_zero());
    if (i == Integrator::Light && environment_particles(scene))
        return "the light integrator starts the environment map's particles towards the sphere around the bounded shapes: the "
               "map seen directly, and its light on planes outside that sphere, are missing from the image; render with "
               "--integrator hybrid (or path)";
    if (i == Integrator::Light && sky)
        return "the light integrator starts particles at lights, emitting surfaces and environment maps only: the background "
               "and ambient light are missing from the image; render with --integrator hybrid (or path)";
    return "";
}

KernelPlan plan_kernels(const Scene& scene, const PlanFlags& flags) {
    KernelPlan plan;
    plan.bins = active_bins(scene, flags.generic, flags.lane_width);
    const int groups = plan.bins.lane_groups();
    plan.features = flags.generic ? Features::generic(groups, flags.fp64) : analyse_features(scene, flags.fp64);
    plan.features.lane_width = flags.lane_width;
    plan.features.rays_alone = flags.rays_alone;
    plan.features.lane_groups = groups;
    plan.features.integrator = scene.render.integrator;  // generic means every feature, not another integrator
    plan.features.hero = scene.render.dispersion == DispersionMode::Hero;
    if (flags.generic) {
        const Features own = analyse_features(scene, flags.fp64);
        plan.features.polarisation = own.polarisation;
        plan.features.polariser = own.polariser;
        plan.features.polarised_output = own.polarised_output;
    }

    std::vector<Integrator> kinds{plan.features.integrator};
    if (splits_path_space(plan.features.integrator)) {
        // Each part only where it owns some light; a scene lit by nothing keeps the path part.
        const bool light_part = light_tracer_owns_light(scene);
        plan.features.photon_merging = photon_merging_runs(scene);
        kinds.clear();
        // Merging: the light part first, since the camera paths gather the pass's photons.
        if (plan.features.photon_merging) kinds.push_back(Integrator::Light);
        if (camera_paths_find_light(scene) || !light_part || plan.features.photon_merging) kinds.push_back(Integrator::Path);
        if (light_part && !plan.features.photon_merging) kinds.push_back(Integrator::Light);
    }
    for (Integrator kind : kinds) {
        KernelPart part;
        part.features = plan.features;
        part.features.integrator = kind;
        part.features.hybrid = splits_path_space(plan.features.integrator);
        part.features.sppm = plan.features.integrator == Integrator::Sppm && plan.features.photon_merging;
        part.options = part.features.build_options();
        plan.parts.push_back(std::move(part));
    }
    return plan;
}

}  // namespace spectrace
