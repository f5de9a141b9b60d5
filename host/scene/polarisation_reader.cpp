#include "scene/polarisation_reader.h"

#include <cmath>

#include <fmt/format.h>

#include "scene/spectrum_reader.h"

namespace spectrace {

Vec3 beam_polarisation_frame(const Vec3& direction) {
    const Vec3 up = std::abs(direction.y) > 0.999 ? Vec3{0, 0, 1} : Vec3{0, 1, 0};
    return normalize(cross(up, direction));
}

PolariserMaterial read_polariser(const JsonReader& r, const SpectralSettings& range) {
    r.expect_object({"type", "axis", "transmittance", "blocked"});
    PolariserMaterial p;
    p.axis = normalize(r.at("axis").direction());
    if (auto t = r.find("transmittance")) p.transmittance = read_spectrum(*t, SpectrumRole::Reflectance);
    if (auto b = r.find("blocked")) p.blocked = read_spectrum(*b, SpectrumRole::Reflectance);
    for (double nm = range.min_nm;; nm = std::min(nm + 1, range.max_nm)) {
        const double k1 = p.transmittance.at(nm), k2 = p.blocked.at(nm);
        if (!(k1 >= 0 && k1 <= 1)) r.at("transmittance").fail(fmt::format("a transmittance in [0, 1]; at {} nm it is {}", nm, k1));
        if (!(k2 >= 0 && k2 <= k1))
            r.at("blocked").fail(fmt::format("a transmittance across the axis in [0, transmittance]; at {} nm it is {} against {}", nm, k2, k1));
        if (nm == range.max_nm) break;
    }
    return p;
}

std::array<double, 3> read_beam_polarisation(const JsonReader& r) {
    r.expect_object({"linear", "stokes"});
    if (r.has("linear") == r.has("stokes")) r.fail("either \"linear\" (an angle in degrees) or \"stokes\" ([S0, S1, S2, S3])");
    if (auto a = r.find("linear")) {
        const double deg = a->number();
        if (!std::isfinite(deg) || std::abs(deg) > 1e6) a->fail("a finite angle in degrees");
        const double t = 2 * deg * M_PI / 180;
        return {std::cos(t), std::sin(t), 0};
    }
    const JsonReader s = r.at("stokes");
    if (s.array_size() != 4) s.fail("[S0, S1, S2, S3]: four numbers");
    double v[4];
    for (std::size_t i = 0; i < 4; ++i) {
        v[i] = s.at(i).number();
        if (!std::isfinite(v[i])) s.at(i).fail("a finite number");
    }
    if (!(v[0] > 0)) s.at(std::size_t{0}).fail("S0 > 0 (the intensity)");
    const double p2 = v[1] * v[1] + v[2] * v[2] + v[3] * v[3];
    if (p2 > v[0] * v[0] * (1 + 1e-9))
        s.fail(fmt::format("a physical Stokes vector, S1^2 + S2^2 + S3^2 <= S0^2 (degree of polarisation {:.4g} > 1)",
                           std::sqrt(p2) / v[0]));
    const double scale = std::sqrt(p2) > v[0] ? std::sqrt(p2) : v[0];  // rounding past 1 taken back
    return {v[1] / scale, v[2] / scale, v[3] / scale};
}

std::optional<PolarisationMode> polarisation_mode_named(const std::string& name) {
    if (name == "auto") return PolarisationMode::Auto;
    if (name == "on") return PolarisationMode::On;
    if (name == "off") return PolarisationMode::Off;
    return std::nullopt;
}

PolarisationMode read_polarisation_mode(const JsonReader& r) {
    const auto mode = polarisation_mode_named(r.string());
    if (!mode) r.fail("\"auto\", \"on\" or \"off\"");
    return *mode;
}

std::string polarisation_needed_by(const Scene& scene) {
    if (scene.render.polarised_output) return "the output is polarised (--polarised)";
    for (const auto& s : scene.shapes) {
        const Material& m = scene.materials[static_cast<std::size_t>(s.material)];
        if (m.is<PolariserMaterial>()) return fmt::format("material \"{}\" is a polariser", m.name);
    }
    for (std::size_t i = 0; i < scene.beam_lights.size(); ++i) {
        const auto& s = scene.beam_lights[i].stokes;
        if (s[0] != 0 || s[1] != 0 || s[2] != 0) return fmt::format("beam {} of /lights' beams is polarised", i);
    }
    return "";
}

void check_polarisation_off(const Scene& scene, const JsonReader& root) {
    if (scene.render.polarisation != PolarisationMode::Off) return;
    const std::string why = polarisation_needed_by(scene);
    if (!why.empty()) root.at("render").at("polarisation").fail(fmt::format("\"auto\" or \"on\": {}, which needs polarisation", why));
}

}  // namespace spectrace
