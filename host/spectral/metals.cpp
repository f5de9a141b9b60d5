#include "spectral/metals.h"

#include <algorithm>

#include "spectral/ior.h"

namespace spectrace {

namespace {

constexpr const char* kJohnsonChristy =
    "P. B. Johnson and R. W. Christy, Optical constants of the noble metals, Phys. Rev. B 6, 4370 (1972), "
    "as tabulated by the refractiveindex.info database (Au, Ag, Cu /nk/Johnson.yml), 284-1088 nm";

constexpr const char* kJohnsonChristyTransition =
    "P. B. Johnson and R. W. Christy, Optical constants of transition metals: Ti, V, Cr, Mn, Fe, Co, Ni, and Pd, "
    "Phys. Rev. B 9, 5056 (1974), as tabulated by the refractiveindex.info database (Cr, Fe, Ni, Ti, Pd "
    "/nk/Johnson.yml), 284-1088 nm";

// The rows over about 280-1090 nm (the renderer's range is 360-830 nm), exactly as published:
// (vacuum um, n, k).
const std::vector<MetalIndex::Row> kAuRows = {
    {0.2844, 1.47, 1.869}, {0.2924, 1.49, 1.878}, {0.3009, 1.53, 1.889}, {0.3107, 1.53, 1.893},
    {0.3204, 1.54, 1.898}, {0.3315, 1.48, 1.883}, {0.3425, 1.48, 1.871}, {0.3542, 1.50, 1.866},
    {0.3679, 1.48, 1.895}, {0.3815, 1.46, 1.933}, {0.3974, 1.47, 1.952}, {0.4133, 1.46, 1.958},
    {0.4305, 1.45, 1.948}, {0.4509, 1.38, 1.914}, {0.4714, 1.31, 1.849}, {0.4959, 1.04, 1.833},
    {0.5209, 0.62, 2.081}, {0.5486, 0.43, 2.455}, {0.5821, 0.29, 2.863}, {0.6168, 0.21, 3.272},
    {0.6595, 0.14, 3.697}, {0.7045, 0.13, 4.103}, {0.7560, 0.14, 4.542}, {0.8211, 0.16, 5.083},
    {0.8920, 0.17, 5.663}, {0.9840, 0.22, 6.350}, {1.0880, 0.27, 7.150}};

const std::vector<MetalIndex::Row> kAgRows = {
    {0.2844, 1.41, 1.264}, {0.2924, 1.39, 1.161}, {0.3009, 1.34, 0.964}, {0.3107, 1.13, 0.616},
    {0.3204, 0.81, 0.392}, {0.3315, 0.17, 0.829}, {0.3425, 0.14, 1.142}, {0.3542, 0.10, 1.419},
    {0.3679, 0.07, 1.657}, {0.3815, 0.05, 1.864}, {0.3974, 0.05, 2.070}, {0.4133, 0.05, 2.275},
    {0.4305, 0.04, 2.462}, {0.4509, 0.04, 2.657}, {0.4714, 0.05, 2.869}, {0.4959, 0.05, 3.093},
    {0.5209, 0.05, 3.324}, {0.5486, 0.06, 3.586}, {0.5821, 0.05, 3.858}, {0.6168, 0.06, 4.152},
    {0.6595, 0.05, 4.483}, {0.7045, 0.04, 4.838}, {0.7560, 0.03, 5.242}, {0.8211, 0.04, 5.727},
    {0.8920, 0.04, 6.312}, {0.9840, 0.04, 6.992}, {1.0880, 0.04, 7.795}};

const std::vector<MetalIndex::Row> kCuRows = {
    {0.2844, 1.45, 1.633}, {0.2924, 1.42, 1.633}, {0.3009, 1.40, 1.679}, {0.3107, 1.38, 1.729},
    {0.3204, 1.38, 1.783}, {0.3315, 1.34, 1.821}, {0.3425, 1.36, 1.864}, {0.3542, 1.37, 1.916},
    {0.3679, 1.36, 1.975}, {0.3815, 1.33, 2.045}, {0.3974, 1.32, 2.116}, {0.4133, 1.28, 2.207},
    {0.4305, 1.25, 2.305}, {0.4509, 1.24, 2.397}, {0.4714, 1.25, 2.483}, {0.4959, 1.22, 2.564},
    {0.5209, 1.18, 2.608}, {0.5486, 1.02, 2.577}, {0.5821, 0.70, 2.704}, {0.6168, 0.30, 3.205},
    {0.6595, 0.22, 3.747}, {0.7045, 0.21, 4.205}, {0.7560, 0.24, 4.665}, {0.8211, 0.26, 5.180},
    {0.8920, 0.30, 5.768}, {0.9840, 0.32, 6.421}, {1.0880, 0.36, 7.217}};

const std::vector<MetalIndex::Row> kAlRows = {
    {0.24797, 0.18137, 2.9029}, {0.30996, 0.28003, 3.7081}, {0.32628, 0.31474, 3.9165},
    {0.36466, 0.39877, 4.3957}, {0.41328, 0.52135, 5.0008}, {0.44280, 0.60790, 5.3676},
    {0.47687, 0.72780, 5.7781}, {0.51660, 0.87340, 6.2418}, {0.56357, 1.0728, 6.7839},
    {0.61993, 1.3660, 7.4052}, {0.65225, 1.5724, 7.7354}, {0.68881, 1.8301, 8.0601},
    {0.72932, 2.1606, 8.3565}, {0.77491, 2.6154, 8.4914}, {0.79478, 2.7675, 8.3866},
    {0.81569, 2.7668, 8.2573}, {0.83774, 2.6945, 8.1878}, {0.88561, 2.2802, 8.1134},
    {0.91166, 1.9739, 8.3058}, {0.93928, 1.6784, 8.5970}, {0.96863, 1.4867, 9.0655},
    {0.99988, 1.4359, 9.4939}, {1.0332, 1.3998, 9.8914}};

const std::vector<MetalIndex::Row> kCrRows = {
    {0.284, 1.45, 2.21}, {0.292, 1.48, 2.28}, {0.301, 1.53, 2.34}, {0.311, 1.58, 2.40}, {0.320, 1.65, 2.47},
    {0.332, 1.69, 2.53}, {0.342, 1.76, 2.58}, {0.354, 1.84, 2.64}, {0.368, 1.87, 2.69}, {0.381, 1.92, 2.74},
    {0.397, 2.00, 2.83}, {0.413, 2.08, 2.93}, {0.431, 2.19, 3.04}, {0.451, 2.33, 3.14}, {0.471, 2.51, 3.24},
    {0.496, 2.75, 3.30}, {0.521, 2.94, 3.33}, {0.549, 3.18, 3.33}, {0.582, 3.22, 3.30}, {0.617, 3.17, 3.30},
    {0.659, 3.09, 3.34}, {0.704, 3.05, 3.39}, {0.756, 3.08, 3.42}, {0.821, 3.20, 3.48}, {0.892, 3.30, 3.52},
    {0.984, 3.41, 3.57}, {1.088, 3.58, 3.58}};

const std::vector<MetalIndex::Row> kFeRows = {
    {0.284, 1.64, 1.88}, {0.292, 1.65, 1.94}, {0.301, 1.67, 2.00}, {0.311, 1.69, 2.06}, {0.320, 1.74, 2.12},
    {0.332, 1.78, 2.19}, {0.342, 1.85, 2.27}, {0.354, 1.93, 2.35}, {0.368, 2.02, 2.43}, {0.381, 2.12, 2.50},
    {0.397, 2.24, 2.58}, {0.413, 2.35, 2.65}, {0.431, 2.48, 2.71}, {0.451, 2.59, 2.77}, {0.471, 2.67, 2.82},
    {0.496, 2.74, 2.88}, {0.521, 2.86, 2.91}, {0.549, 2.95, 2.93}, {0.582, 2.94, 2.99}, {0.617, 2.88, 3.05},
    {0.659, 2.92, 3.10}, {0.704, 2.86, 3.19}, {0.756, 2.87, 3.28}, {0.821, 2.94, 3.39}, {0.892, 2.96, 3.56},
    {0.984, 2.92, 3.79}, {1.088, 2.97, 4.06}};

const std::vector<MetalIndex::Row> kNiRows = {
    {0.284, 2.03, 2.23}, {0.292, 2.03, 2.20}, {0.301, 2.02, 2.18}, {0.311, 2.01, 2.18}, {0.320, 1.93, 2.19},
    {0.332, 1.84, 2.22}, {0.342, 1.78, 2.26}, {0.354, 1.74, 2.32}, {0.368, 1.70, 2.40}, {0.381, 1.72, 2.48},
    {0.397, 1.72, 2.57}, {0.413, 1.70, 2.69}, {0.431, 1.71, 2.82}, {0.451, 1.73, 2.95}, {0.471, 1.78, 3.09},
    {0.496, 1.82, 3.25}, {0.521, 1.85, 3.42}, {0.549, 1.92, 3.61}, {0.582, 1.96, 3.80}, {0.617, 1.99, 4.02},
    {0.659, 1.99, 4.26}, {0.704, 2.06, 4.50}, {0.756, 2.13, 4.73}, {0.821, 2.26, 4.97}, {0.892, 2.40, 5.23},
    {0.984, 2.48, 5.55}, {1.088, 2.65, 5.93}};

const std::vector<MetalIndex::Row> kTiRows = {
    {0.284, 1.35, 2.26}, {0.292, 1.40, 2.36}, {0.301, 1.45, 2.46}, {0.311, 1.50, 2.57}, {0.320, 1.55, 2.66},
    {0.332, 1.61, 2.74}, {0.342, 1.72, 2.82}, {0.354, 1.82, 2.87}, {0.368, 1.90, 2.90}, {0.381, 1.99, 2.93},
    {0.397, 2.08, 2.95}, {0.413, 2.14, 2.98}, {0.431, 2.21, 3.01}, {0.451, 2.27, 3.04}, {0.471, 2.32, 3.10},
    {0.496, 2.36, 3.19}, {0.521, 2.44, 3.30}, {0.549, 2.54, 3.43}, {0.582, 2.60, 3.58}, {0.617, 2.67, 3.72},
    {0.659, 2.76, 3.84}, {0.704, 2.86, 3.96}, {0.756, 3.00, 4.01}, {0.821, 3.21, 4.01}, {0.892, 3.29, 3.96},
    {0.984, 3.35, 3.97}, {1.088, 3.50, 4.02}};

const std::vector<MetalIndex::Row> kPdRows = {
    {0.284, 1.18, 2.18}, {0.292, 1.18, 2.23}, {0.301, 1.20, 2.29}, {0.311, 1.21, 2.35}, {0.320, 1.21, 2.42},
    {0.332, 1.20, 2.50}, {0.342, 1.22, 2.57}, {0.354, 1.23, 2.65}, {0.368, 1.24, 2.74}, {0.381, 1.26, 2.83},
    {0.397, 1.30, 2.93}, {0.413, 1.33, 3.03}, {0.431, 1.37, 3.14}, {0.451, 1.41, 3.26}, {0.471, 1.46, 3.39},
    {0.496, 1.52, 3.54}, {0.521, 1.57, 3.68}, {0.549, 1.64, 3.84}, {0.582, 1.68, 4.02}, {0.617, 1.75, 4.21},
    {0.659, 1.80, 4.42}, {0.704, 1.86, 4.65}, {0.756, 1.95, 4.89}, {0.821, 2.06, 5.19}, {0.892, 2.23, 5.50},
    {0.984, 2.34, 5.89}, {1.088, 2.52, 6.33}};

// Every 12th row of the Lorentz-Drude model's 359 over 270-1098 nm: the model is smooth, and the
// normal-incidence reflectance between these rows differs from the full table's by < 2.3e-4.
const std::vector<MetalIndex::Row> kPtRows = {
    {2.7028e-01, 1.4563e+00, 1.9254e+00}, {2.8328e-01, 1.4601e+00, 2.0302e+00}, {2.9691e-01, 1.4738e+00, 2.1400e+00},
    {3.1120e-01, 1.4969e+00, 2.2524e+00}, {3.2617e-01, 1.5284e+00, 2.3659e+00}, {3.4186e-01, 1.5668e+00, 2.4792e+00},
    {3.5831e-01, 1.6104e+00, 2.5916e+00}, {3.7555e-01, 1.6577e+00, 2.7031e+00}, {3.9362e-01, 1.7070e+00, 2.8143e+00},
    {4.1256e-01, 1.7573e+00, 2.9262e+00}, {4.3241e-01, 1.8079e+00, 3.0402e+00}, {4.5321e-01, 1.8589e+00, 3.1578e+00},
    {4.7502e-01, 1.9106e+00, 3.2804e+00}, {4.9787e-01, 1.9643e+00, 3.4091e+00}, {5.2182e-01, 2.0213e+00, 3.5443e+00},
    {5.4693e-01, 2.0831e+00, 3.6863e+00}, {5.7324e-01, 2.1509e+00, 3.8345e+00}, {6.0082e-01, 2.2261e+00, 3.9881e+00},
    {6.2973e-01, 2.3092e+00, 4.1457e+00}, {6.6003e-01, 2.4007e+00, 4.3061e+00}, {6.9179e-01, 2.5002e+00, 4.4678e+00},
    {7.2507e-01, 2.6072e+00, 4.6298e+00}, {7.5996e-01, 2.7207e+00, 4.7909e+00}, {7.9652e-01, 2.8393e+00, 4.9509e+00},
    {8.3484e-01, 2.9617e+00, 5.1099e+00}, {8.7501e-01, 3.0865e+00, 5.2685e+00}, {9.1711e-01, 3.2130e+00, 5.4283e+00},
    {9.6123e-01, 3.3410e+00, 5.5911e+00}, {1.0075e+00, 3.4717e+00, 5.7591e+00}, {1.0560e+00, 3.6076e+00, 5.9342e+00},
    {1.0981e+00, 3.7276e+00, 6.0860e+00}};

const std::vector<MetalIndex>& catalogue() {
    static const std::vector<MetalIndex> list = {
        {"Au", kJohnsonChristy, kAuRows},
        {"Ag", kJohnsonChristy, kAgRows},
        {"Cu", kJohnsonChristy, kCuRows},
        {"Al", "A. D. Rakic, Algorithm for the determination of intrinsic optical constants of metal films: application "
         "to aluminum, Applied Optics 34, 4755 (1995), as tabulated by the refractiveindex.info database "
         "(Al/nk/Rakic.yml), 248-1033 nm", kAlRows},
        {"Cr", kJohnsonChristyTransition, kCrRows},
        {"Fe", kJohnsonChristyTransition, kFeRows},
        {"Ni", kJohnsonChristyTransition, kNiRows},
        {"Ti", kJohnsonChristyTransition, kTiRows},
        {"Pd", kJohnsonChristyTransition, kPdRows},
        {"Pt", "A. D. Rakic, A. B. Djurisic, J. M. Elazar and M. L. Majewski, Optical properties of metallic films for "
         "vertical-cavity optoelectronic devices, Applied Optics 37, 5271 (1998), Lorentz-Drude model, as tabulated "
         "by the refractiveindex.info database (Pt/nk/Rakic-LD.yml), 270-1098 nm", kPtRows},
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
