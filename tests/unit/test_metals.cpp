// The metal catalogue, the conductor material and thin-film coatings as the scene loader reads
// them: normal-incidence reflectance against the published tables (tests/reference-values.md),
// colours against colour-science, bad input.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include <fmt/format.h>

#include "scene/scene_loader.h"
#include "spectral/cie.h"
#include "spectral/ior.h"
#include "spectral/metals.h"
#include "util/errors.h"

using namespace spectrace;

namespace {

std::string conductor_scene(const std::string& material, const std::string& spectral = "") {
    return fmt::format(R"({{"camera": {{"position": [0, 0, 5], "look_at": [0, 0, 0]}}, {}
        "materials": {{"metal": {}}}, "shapes": [{{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "metal"}}]}})",
                       spectral, material);
}

const MirrorMaterial& metal_of(const Scene& s) { return *s.materials.at(0).as<MirrorMaterial>(); }

// The air wavelength whose vacuum wavelength is `vacuum_nm` (l n_air(l) = vacuum_nm, by fixed point).
double air_wavelength(double vacuum_nm) {
    double nm = vacuum_nm;
    for (int i = 0; i < 6; ++i) nm = vacuum_nm / air_index(nm);
    return nm;
}

std::string load_error(const std::string& json) {
    try {
        parse_scene(json, "metal.json");
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no error for " << json;
    return "";
}

}  // namespace

TEST(Metals, NormalReflectanceInVacuumIsTheClosedFormOfThePublishedRows) {
    // Rows of Johnson and Christy (1972 and 1974), Rakic (1995) and Rakic et al. (1998): (vacuum um, n, k).
    struct Row {
        const char* metal;
        double um, n, k;
    };
    const Row rows[] = {{"Au", 0.4959, 1.04, 1.833}, {"Au", 0.5821, 0.29, 2.863}, {"Au", 0.6595, 0.14, 3.697},
                        {"Ag", 0.4133, 0.05, 2.275}, {"Ag", 0.5486, 0.06, 3.586}, {"Ag", 0.7045, 0.04, 4.838},
                        {"Cu", 0.5209, 1.18, 2.608}, {"Cu", 0.6168, 0.30, 3.205}, {"Cu", 0.7560, 0.24, 4.665},
                        {"Al", 0.41328, 0.52135, 5.0008}, {"Al", 0.56357, 1.0728, 6.7839}, {"Al", 0.81569, 2.7668, 8.2573},
                        {"Cr", 0.549, 3.18, 3.33}, {"Fe", 0.549, 2.95, 2.93}, {"Ni", 0.549, 1.92, 3.61},
                        {"Ti", 0.549, 2.54, 3.43}, {"Pd", 0.549, 1.64, 3.84}, {"Pt", 0.54693, 2.0831, 3.6863}};
    for (const Row& r : rows) {
        const Scene s = parse_scene(conductor_scene(fmt::format(R"({{"type": "conductor", "metal": "{}", "outside": "vacuum"}})", r.metal)),
                                    "metal.json");
        const double nm = air_wavelength(r.um * 1e3);
        const double closed = ((r.n - 1) * (r.n - 1) + r.k * r.k) / ((r.n + 1) * (r.n + 1) + r.k * r.k);
        EXPECT_NEAR(metal_of(s).reflectance.spectrum.at(nm), closed, 1e-9) << r.metal << " " << r.um;
        // Relative to air, as every index in a scene: the absolute index over n_air.
        EXPECT_NEAR(metal_of(s).conductor->eta.at(nm) * air_index(nm), r.n, 1e-9) << r.metal;
        EXPECT_NEAR(metal_of(s).conductor->k.at(nm) * air_index(nm), r.k, 1e-9) << r.metal;
    }
    // In air the metal's index is seen relative to air's, a change of 3e-4 in the indices.
    const Scene in_air = parse_scene(conductor_scene(R"({"type": "conductor", "metal": "Au"})"), "metal.json");
    const double nm = air_wavelength(582.1), na = air_index(nm);
    EXPECT_NEAR(metal_of(in_air).reflectance.spectrum.at(nm), normal_reflectance(0.29 / na, 2.863 / na), 1e-12);
}

TEST(Metals, ColoursAgreeWithColourScience) {
    // CIE 1931 XYZ (D65, white Y = 100) of each metal's normal-incidence reflectance in vacuum, by
    // colour-science 0.4.4 (tools/metal_colours.py), against spectrace's CIE tables (1 nm sums).
    // colour-science's D65 is tabulated every 5 nm to 780 nm and interpolated; spectrace's is linear
    // between 5 nm samples and extended to 830 nm: 1e-3 of each value covers the difference.
    const std::pair<const char*, std::array<double, 3>> expected[] = {{"Au", {75.44188, 76.83883, 45.34335}},
                                                                      {"Ag", {93.63485, 98.46670, 106.56388}},
                                                                      {"Cu", {70.16042, 68.15171, 58.87120}},
                                                                      {"Al", {86.81373, 91.45014, 100.31961}},
                                                                      {"Cr", {52.55245, 55.45233, 60.36142}},
                                                                      {"Fe", {49.11954, 51.53772, 54.11259}},
                                                                      {"Ni", {61.82625, 64.70407, 62.51813}},
                                                                      {"Ti", {56.02588, 58.51074, 59.66220}},
                                                                      {"Pd", {66.91586, 70.13622, 71.72497}},
                                                                      {"Pt", {61.29552, 64.23717, 64.38231}}};
    for (const auto& [metal, xyz] : expected) {
        const Scene s = parse_scene(conductor_scene(fmt::format(R"({{"type": "conductor", "metal": "{}", "outside": "vacuum"}})", metal)),
                                    "metal.json");
        std::array<double, 3> sum{};
        double white = 0;
        for (int nm = 360; nm <= 830; ++nm) {
            const auto c = cie::cmf_at(nm);
            const double e = cie::d65_at(nm);
            for (int i = 0; i < 3; ++i) sum[i] += metal_of(s).reflectance.spectrum.at(nm) * e * c[i];
            white += e * c[1];
        }
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(100 * sum[i] / white, xyz[i], 1e-3 * xyz[i]) << metal << " channel " << i;
    }
}

TEST(Metals, GoldIsYellowAndSilverNeutral) {
    // Gold absorbs blue (R ~ 0.38 at 450 nm, ~0.96 at 700 nm); silver reflects > 0.9 from 420 nm up.
    const Scene au = parse_scene(conductor_scene(R"({"type": "conductor", "metal": "Au"})"), "metal.json");
    const Scene ag = parse_scene(conductor_scene(R"({"type": "conductor", "metal": "Ag"})"), "metal.json");
    EXPECT_LT(metal_of(au).reflectance.spectrum.at(450), 0.42);
    EXPECT_GT(metal_of(au).reflectance.spectrum.at(700), 0.95);
    for (double nm = 420; nm <= 780; nm += 20) EXPECT_GT(metal_of(ag).reflectance.spectrum.at(nm), 0.9) << nm;
}

TEST(Metals, BadConductorsAreRefusedWithThePath) {
    const auto expect = [](const std::string& material, std::initializer_list<const char*> parts) {
        const std::string e = load_error(conductor_scene(material));
        for (const char* p : parts) EXPECT_NE(e.find(p), std::string::npos) << e << "\nlacks: " << p;
    };
    expect(R"({"type": "conductor", "metal": "gold"})", {"metal.json", "/materials/metal/metal", "\"Au\", \"Ag\", \"Cu\", \"Al\", \"Cr\""});
    expect(R"({"type": "conductor", "eta": 0.2, "k": -1})", {"/materials/metal/k", "a number in [0, inf]", "-1"});
    expect(R"({"type": "conductor", "eta": 0, "k": 3})", {"/materials/metal/eta", "above 0"});
    expect(R"({"type": "conductor", "eta": {"table": [[400, 0.5], [700, 0]]}, "k": 3})",
           {"/materials/metal/eta", "above 0", "it is 0 at 700 nm"});
    expect(R"({"type": "conductor", "eta": 0.2})", {"/materials/metal", "missing required key \"k\""});
    expect(R"({"type": "conductor", "metal": "Au", "k": 3})", {"/materials/metal", "either \"metal\""});
    expect(R"({"type": "conductor", "eta": {"lines": [[589, 1]]}, "k": 3})", {"/materials/metal/eta/lines", "only for emitters"});
    expect(R"({"type": "conductor", "metal": "Au", "outside": "glass"})", {"/materials/metal/outside", "a medium"});
    expect(R"({"type": "conductor", "metal": "Au", "roughness": 0.1})", {"/materials/metal", "roughness"});
}

TEST(Metals, ATableOfEtaAndKIsAMetalToo) {
    const Scene s = parse_scene(conductor_scene(R"({"type": "conductor", "eta": {"table": [[400, 1.5], [700, 0.2]]},
                                                   "k": {"table": [[400, 1.9], [700, 4.0]]}})"),
                                "metal.json");
    EXPECT_NEAR(metal_of(s).reflectance.spectrum.at(550), normal_reflectance(0.85, 2.95), 1e-12);
}

TEST(Coating, BadFilmsAreRefusedWithThePath) {
    const auto expect = [](const std::string& material, std::initializer_list<const char*> parts) {
        const std::string e = load_error(conductor_scene(material));
        for (const char* p : parts) EXPECT_NE(e.find(p), std::string::npos) << e << "\nlacks: " << p;
    };
    expect(R"({"type": "dielectric", "ior": 1.5, "coating": {"ior": 1.38, "thickness": -5}})",
           {"metal.json", "/materials/metal/coating/thickness", "[0, 100000]"});
    expect(R"({"type": "dielectric", "ior": 1.5, "coating": {"ior": 0.8, "thickness": 100}})",
           {"/materials/metal/coating/ior", ">= 1"});
    expect(R"({"type": "dielectric", "ior": 1.5, "coating": {"ior": 1.38}})", {"/materials/metal/coating", "\"thickness\""});
    expect(R"({"type": "conductor", "metal": "Ag", "coating": {"ior": 1.38, "thickness": {"from": [1, 100], "to": [1, 300]}}})",
           {"/materials/metal/coating/thickness/to", "a height other than"});
    expect(R"({"type": "conductor", "metal": "Ag", "coating": {"ior": 1.38, "thickness": {"from": [1, 100]}}})",
           {"/materials/metal/coating/thickness", "\"to\""});
    // Only interfaces with an index carry a film: a Lambert surface or a mirror has none.
    expect(R"({"type": "lambert", "coating": {"ior": 1.38, "thickness": 100}})", {"/materials/metal/coating", "unknown key"});
    expect(R"({"type": "mirror", "coating": {"ior": 1.38, "thickness": 100}})", {"/materials/metal/coating", "unknown key"});
}
