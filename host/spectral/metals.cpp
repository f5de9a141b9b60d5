#include "spectral/metals.h"

#include <algorithm>

#include "spectral/ior.h"

namespace spectrace {

namespace {

constexpr const char* kJohnsonChristy =
    "P. B. Johnson and R. W. Christy, Optical constants of the noble metals, Phys. Rev. B 6, 4370 (1972), "
    "as tabulated by the refractiveindex.info database (Au, Ag, Cu /nk/Johnson.yml), 284-1088 nm";

// The rows over 284-1088 nm (the renderer's range is 360-830 nm), exactly as published.
const std::vector<MetalIndex>& catalogue() {
    static const std::vector<MetalIndex> list = {
        {"Au", kJohnsonChristy,
         {{0.2844, 1.47, 1.869}, {0.2924, 1.49, 1.878}, {0.3009, 1.53, 1.889}, {0.3107, 1.53, 1.893},
          {0.3204, 1.54, 1.898}, {0.3315, 1.48, 1.883}, {0.3425, 1.48, 1.871}, {0.3542, 1.50, 1.866},
          {0.3679, 1.48, 1.895}, {0.3815, 1.46, 1.933}, {0.3974, 1.47, 1.952}, {0.4133, 1.46, 1.958},
          {0.4305, 1.45, 1.948}, {0.4509, 1.38, 1.914}, {0.4714, 1.31, 1.849}, {0.4959, 1.04, 1.833},
          {0.5209, 0.62, 2.081}, {0.5486, 0.43, 2.455}, {0.5821, 0.29, 2.863}, {0.6168, 0.21, 3.272},
          {0.6595, 0.14, 3.697}, {0.7045, 0.13, 4.103}, {0.7560, 0.14, 4.542}, {0.8211, 0.16, 5.083},
          {0.8920, 0.17, 5.663}, {0.9840, 0.22, 6.350}, {1.0880, 0.27, 7.150}}},
        {"Ag", kJohnsonChristy,
         {{0.2844, 1.41, 1.264}, {0.2924, 1.39, 1.161}, {0.3009, 1.34, 0.964}, {0.3107, 1.13, 0.616},
          {0.3204, 0.81, 0.392}, {0.3315, 0.17, 0.829}, {0.3425, 0.14, 1.142}, {0.3542, 0.10, 1.419},
          {0.3679, 0.07, 1.657}, {0.3815, 0.05, 1.864}, {0.3974, 0.05, 2.070}, {0.4133, 0.05, 2.275},
          {0.4305, 0.04, 2.462}, {0.4509, 0.04, 2.657}, {0.4714, 0.05, 2.869}, {0.4959, 0.05, 3.093},
          {0.5209, 0.05, 3.324}, {0.5486, 0.06, 3.586}, {0.5821, 0.05, 3.858}, {0.6168, 0.06, 4.152},
          {0.6595, 0.05, 4.483}, {0.7045, 0.04, 4.838}, {0.7560, 0.03, 5.242}, {0.8211, 0.04, 5.727},
          {0.8920, 0.04, 6.312}, {0.9840, 0.04, 6.992}, {1.0880, 0.04, 7.795}}},
        {"Cu", kJohnsonChristy,
         {{0.2844, 1.45, 1.633}, {0.2924, 1.42, 1.633}, {0.3009, 1.40, 1.679}, {0.3107, 1.38, 1.729},
          {0.3204, 1.38, 1.783}, {0.3315, 1.34, 1.821}, {0.3425, 1.36, 1.864}, {0.3542, 1.37, 1.916},
          {0.3679, 1.36, 1.975}, {0.3815, 1.33, 2.045}, {0.3974, 1.32, 2.116}, {0.4133, 1.28, 2.207},
          {0.4305, 1.25, 2.305}, {0.4509, 1.24, 2.397}, {0.4714, 1.25, 2.483}, {0.4959, 1.22, 2.564},
          {0.5209, 1.18, 2.608}, {0.5486, 1.02, 2.577}, {0.5821, 0.70, 2.704}, {0.6168, 0.30, 3.205},
          {0.6595, 0.22, 3.747}, {0.7045, 0.21, 4.205}, {0.7560, 0.24, 4.665}, {0.8211, 0.26, 5.180},
          {0.8920, 0.30, 5.768}, {0.9840, 0.32, 6.421}, {1.0880, 0.36, 7.217}}},
        {"Al",
         "A. D. Rakic, Algorithm for the determination of intrinsic optical constants of metal films: application "
         "to aluminum, Applied Optics 34, 4755 (1995), as tabulated by the refractiveindex.info database "
         "(Al/nk/Rakic.yml), 248-1033 nm",
         {{0.24797, 0.18137, 2.9029}, {0.30996, 0.28003, 3.7081}, {0.32628, 0.31474, 3.9165},
          {0.36466, 0.39877, 4.3957}, {0.41328, 0.52135, 5.0008}, {0.44280, 0.60790, 5.3676},
          {0.47687, 0.72780, 5.7781}, {0.51660, 0.87340, 6.2418}, {0.56357, 1.0728, 6.7839},
          {0.61993, 1.3660, 7.4052}, {0.65225, 1.5724, 7.7354}, {0.68881, 1.8301, 8.0601},
          {0.72932, 2.1606, 8.3565}, {0.77491, 2.6154, 8.4914}, {0.79478, 2.7675, 8.3866},
          {0.81569, 2.7668, 8.2573}, {0.83774, 2.6945, 8.1878}, {0.88561, 2.2802, 8.1134},
          {0.91166, 1.9739, 8.3058}, {0.93928, 1.6784, 8.5970}, {0.96863, 1.4867, 9.0655},
          {0.99988, 1.4359, 9.4939}, {1.0332, 1.3998, 9.8914}}},
    };
    return list;
}

// Linear between rows at vacuum wavelength um; the end rows outside.
template <class Part>
double lookup(const std::vector<MetalIndex::Row>& rows, double um, Part part) {
    if (um <= rows.front().um) return part(rows.front());
    if (um >= rows.back().um) return part(rows.back());
    const auto hi = std::upper_bound(rows.begin(), rows.end(), um, [](double x, const MetalIndex::Row& r) { return x < r.um; });
    const auto lo = hi - 1;
    const double t = (um - lo->um) / (hi->um - lo->um);
    return part(*lo) + t * (part(*hi) - part(*lo));
}

}  // namespace

double MetalIndex::n_at(double nm) const {
    const double n_air = air_index(nm);
    return lookup(rows, nm * n_air * 1e-3, [](const Row& r) { return r.n; }) / n_air;
}

double MetalIndex::k_at(double nm) const {
    const double n_air = air_index(nm);
    return lookup(rows, nm * n_air * 1e-3, [](const Row& r) { return r.k; }) / n_air;
}

double MetalIndex::min_nm() const { return rows.front().um * 1e3 / air_index(rows.front().um * 1e3); }
double MetalIndex::max_nm() const { return rows.back().um * 1e3 / air_index(rows.back().um * 1e3); }

std::optional<MetalIndex> catalogue_metal(const std::string& name) {
    for (const MetalIndex& m : catalogue())
        if (m.name == name) return m;
    return std::nullopt;
}

std::vector<std::string> catalogue_metal_names() {
    std::vector<std::string> names;
    for (const MetalIndex& m : catalogue()) names.push_back(m.name);
    return names;
}

double normal_reflectance(double n, double k) {
    return ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
}

}  // namespace spectrace
