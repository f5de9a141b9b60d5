// Helpers shared by the tests: one OpenCL device session for the whole test binary, scenes from
// inline JSON, and running the spectrace command line.
#pragma once

#include <array>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "device/device_session.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace spectrace::support {

// The first usable device (PoCL's CPU device in CI); kernel binaries cached in the build folder.
DeviceSession& device();

Scene scene_from_json(const std::string& json);

// A shipped scene (scenes/NAME.json) at the given size and sample count, with no time budget or
// target error of its own.
Scene shipped_scene(const std::string& name, int width, int height, int spp);

struct CommandResult {
    int exit_code = -1;
    std::string output;  // stdout and stderr together
};

// Runs the spectrace binary with `args` (a shell fragment); `env` is prepended (e.g. "FOO=1").
CommandResult run_spectrace(const std::string& args, const std::string& env = "");

// The mean over pixels of each pixel's mean over bins, with the standard error of that mean (the
// pixels taken as independent samples of one value, as in a furnace or behind a slab).
struct MeanAndError {
    double mean = 0, standard_error = 0;
};
MeanAndError pixel_mean(const RenderResult& r);

// The luminance (Y) of a render averaged over its pixels.
double image_mean_luminance(const std::vector<float>& xyz);

// A render's colour averaged over its pixels, in linear Rec.709.
std::array<double, 3> image_mean_rgb(const RenderResult& r);

// XYZ summed over each of kBlocks x kBlocks blocks of the image, 3 numbers per block: they move if
// light is lost, added, put in the wrong place or given the wrong colour.
constexpr int kBlocks = 4;
std::vector<double> block_sums(const RenderResult& r);

// Per-seed values: their mean and the variance of that mean (the spread over seeds / seeds).
struct OverSeeds {
    std::vector<double> mean, variance_of_mean;
    int seeds = 0;
};
OverSeeds over_seed_values(const std::vector<std::vector<double>>& per_seed);

// Renders `scene` with seeds 1..seeds and returns the mean image luminance, its standard error
// over the seeds (the honest error bar for heavy-tailed estimators such as caustics), the
// renders' mean estimated relative error, and the block sums over the seeds.
struct SeedStatistics {
    double mean = 0, standard_error = 0, relative_error = 0;
    OverSeeds blocks;
};
SeedStatistics over_seeds(Scene scene, int seeds = 8);
// The same, rendered by `integrator`.
SeedStatistics over_seeds(Scene scene, Integrator integrator);

// Two unbiased estimates of one image agree block by block: every block's X, Y and Z differ by
// less than the bound that all of them together stay within with probability 1 - 1e-3 when the
// two estimate the same image: Student's t with seeds - 1 degrees of freedom (Welch's smallest)
// at the Sidak-corrected level for the number of blocks that hold light. A block's tolerance
// also allows 1e-3 of its value for float rounding. The failure message names the worst block.
::testing::AssertionResult same_image(const OverSeeds& a, const OverSeeds& b);
::testing::AssertionResult same_image(const SeedStatistics& a, const SeedStatistics& b);

// Student's t distribution: P(|T| > t) with `dof` degrees of freedom, and the t that it is p at.
double student_t_two_sided_p(double t, double dof);
double student_t_two_sided_quantile(double p, double dof);

// A render made once per test build and kept in the build folder (test-references/): long
// references that several tests compare with. Only the XYZ image (and the size) is kept.
RenderResult reference_render(const Scene& scene, const std::string& name);

// A fresh empty folder under the build tree for one test's files.
std::string temp_folder(const std::string& name);

// An image of width x height texels (texel(x, y): its values, from the top row) written to
// temp_folder(name) + "/" + file in the file's format (by its extension: float EXR, 8-bit PNG
// with values in [0, 1] rounded to codes); returns its path.
std::string write_image(const std::string& name, const std::string& file, int width, int height,
                        const std::function<std::array<float, 3>(int, int)>& texel);

// An environment map of width x height texels (texel(x, y): its linear Rec.709 colour) written
// as an EXR in temp_folder("environment-" + name); returns its path.
std::string write_environment_map(const std::string& name, int width, int height,
                                  const std::function<std::array<float, 3>(int, int)>& texel);

// Snell's law for unit vectors, for the tests' analytic ray traces: d arriving, n the unit normal
// against d, eta = n_i / n_t; false at total internal reflection. With `transmittance`, multiplies
// it by the unpolarised Fresnel transmittance of the crossing.
bool refract(Vec3 d, Vec3 n, double eta, Vec3* out, double* transmittance = nullptr);

// A camera looking at the plane y = 0 made of `material` (JSON) at `deg` from its normal, through
// a field of view so narrow that every ray meets it within 1e-4 degrees of that, under a sky of
// radiance 1, over a black floor at y = -1 (what the plane lets through is lost); 16 bins at their
// centres over 380-780 nm, 4x4 pixels.
std::string plane_under_sky(double deg, const std::string& material, const std::string& integrator = "whitted");

// The plane under `material` rendered against the plane as a mirror of reflectance(nm) at the bin
// centres: every XYZ value within `tolerance` of the mirror's, relative (plus 1e-7).
void expect_reflects_like_mirror(const std::string& material, double deg, const std::function<double(double)>& reflectance,
                                 const std::string& integrator = "whitted", double tolerance = 3e-5);

}  // namespace spectrace::support
