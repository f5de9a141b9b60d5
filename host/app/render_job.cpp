#include "app/render_job.h"

#include <charconv>
#include <string_view>
#include <filesystem>

#include <fmt/format.h>

#include "app/film_file.h"
#include "scene/polarisation_reader.h"
#include "scene/scene_loader.h"
#include "util/errors.h"
#include "util/temporary_file.h"

namespace spectrace {

namespace fs = std::filesystem;

namespace {

// The scene with the command line's values in place of its own.
Scene load_with_overrides(const RenderCommand& cmd) {
    LoadOptions load;
    load.sandbox = cmd.sandbox;
    load.ocio_config = cmd.ocio_config;
    if (!cmd.integrator.empty()) load.integrator = integrator_named(cmd.integrator);
    Scene scene = load_scene(cmd.scene, load);
    if (cmd.bins > 0) scene.spectral.bins = cmd.bins;
    if (cmd.width > 0) scene.film.width = cmd.width;
    if (cmd.height > 0) scene.film.height = cmd.height;
    if (!cmd.dispersion.empty()) scene.render.dispersion = *dispersion_mode_named(cmd.dispersion);
    scene.render.polarised_output = cmd.polarised;
    if (!cmd.polarisation.empty()) scene.render.polarisation = *polarisation_mode_named(cmd.polarisation);  // CLI11 checked the name
    if (const std::string why = polarisation_needed_by(scene); scene.render.polarisation == PolarisationMode::Off && !why.empty())
        throw InputError(fmt::format("{}: {} (scene {}), which needs polarisation",
                                     cmd.polarisation.empty() ? "render.polarisation \"off\"" : "--polarisation off", why, cmd.scene));
    if (cmd.seed >= 0) scene.render.seed = static_cast<std::uint32_t>(cmd.seed);
    return scene;
}

RenderControls controls_of(const RenderCommand& cmd) {
    RenderControls controls;
    controls.spp = cmd.spp;
    controls.time_budget_s = cmd.time_budget;
    controls.target_error = cmd.target_error;
    controls.generic = cmd.generic;
    controls.fp64 = cmd.fp64;
    controls.adaptive = !cmd.no_adaptive;
    controls.aov = cmd.aov;
    return controls;
}

// A shard renders a contiguous range of the planned samples and keeps its sums for the film.
ShardPlan plan_shard(const std::array<int, 2>& shard, const Scene& scene, RenderControls& controls) {
    ShardPlan s;
    s.index = shard[0];
    s.count = shard[1];
    const int planned = stop_rules(scene, controls).spp;
    if (planned == StopRules::kNoSampleCap)
        throw InputError("--shard splits a sample count: give --spp (or a scene spp) as well as --time or --target-error");
    s.planned = static_cast<std::uint32_t>(planned);
    s.range = shard_range(s.index, s.count, s.planned);
    if (s.range[1] == 0)
        throw InputError(fmt::format("--shard {}/{}: {} samples leave this shard none", s.index, s.count, planned));
    controls.spp = static_cast<int>(s.range[1]);
    controls.first_sample = s.range[0];
    controls.keep_sums = true;
    controls.target_error = 0;  // a shard's estimate is of its part only: the merge judges the whole
    return s;
}

}  // namespace

std::optional<std::array<int, 2>> parse_shard(const std::string& text) {
    if (text.empty()) return std::nullopt;
    // Digits, a slash, digits, and nothing else (no sign, no space, nothing that wraps).
    auto number = [&](std::string_view digits, int* out) {
        const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), *out);
        return !digits.empty() && digits.front() != '-' && error == std::errc() && end == digits.data() + digits.size();
    };
    const std::size_t slash = text.find('/');
    int k = -1, n = 0;
    if (slash == std::string::npos || !number(std::string_view(text).substr(0, slash), &k) ||
        !number(std::string_view(text).substr(slash + 1), &n) || n < 1 || k < 0 || k >= n)
        throw InputError(fmt::format("--shard {}: expected K/N with 0 <= K < N, e.g. 0/4", text));
    return std::array<int, 2>{k, n};
}

RenderJob plan_job(Scene scene, RenderControls controls, std::optional<std::array<int, 2>> shard) {
    RenderJob job;
    if (shard) job.shard = plan_shard(*shard, scene, controls);
    job.plan = plan_render(scene, controls);
    job.memory = estimate_memory(scene, job.plan.kernels, job.plan.stop.spp);
    job.scene = std::move(scene);
    job.controls = std::move(controls);
    return job;
}

RenderJob plan_render_command(const RenderCommand& cmd) {
    Scene scene = load_with_overrides(cmd);
    const std::optional<std::array<int, 2>> shard = parse_shard(cmd.shard);
    return plan_job(std::move(scene), controls_of(cmd), shard);
}

OutputPlan plan_outputs(const RenderCommand& cmd, const RenderJob& job, const ColorPipeline& color) {
    OutputPlan out;
    out.path = cmd.output.empty() ? fs::path(cmd.scene).stem().string() + ".png" : cmd.output;
    out.stats_file = cmd.stats_file;
    ExportSettings& exp = out.settings;
    exp.working_space = cmd.working_space;
    exp.display = cmd.display;
    exp.exposure_ev = job.scene.film.exposure_ev + (cmd.exposure_set ? cmd.exposure : 0.0);
    exp.spectral = cmd.spectral;
    exp.scene_file = cmd.scene;
    exp.aov = cmd.aov;
    if (job.shard) {
        if (fs::path(out.path).extension() != ".film")
            throw InputError(fmt::format("{}: --shard writes a film file: expected a name ending in .film", out.path));
        check_writable_output(out.path);
        if (cmd.spectral || cmd.aov) throw InputError("--spectral and --aov belong to the merge (spectrace merge), not to a shard");
    } else {
        if (cmd.polarised && !cmd.spectral)
            throw InputError(fmt::format("{}: --polarised adds the Stokes channels S1, S2, S3 to the spectral ones: give --spectral too",
                                         out.path));
        validate_export(out.path, color, exp);
    }
    if (!out.stats_file.empty()) check_writable_output(out.stats_file);
    std::vector<NamedPath> inputs = {{"scene file", cmd.scene}};
    for (const Shape& s : job.scene.shapes)
        if (!s.mesh.file.empty()) inputs.push_back({"OBJ file", s.mesh.file});
    check_outputs_apart({{"output", out.path}, {"--stats output", out.stats_file}}, inputs);
    return out;
}


}  // namespace spectrace
