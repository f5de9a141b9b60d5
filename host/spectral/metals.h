// Measured complex refractive indices n + i k of metals, for the conductor material: gold, silver
// and copper from Johnson and Christy (1972), chromium, iron, nickel, titanium and palladium from
// Johnson and Christy (1974), aluminium from Rakic (1995), platinum from Rakic et al. (1998, the
// Lorentz-Drude model fitted to measurements). Like every index in a
// scene, they are returned relative to air at air wavelengths (ior.h): the tables are absolute
// indices at vacuum wavelengths, so a lookup at air wavelength l reads the table at l n_air(l)
// and divides n and k by n_air(l).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace spectrace {

struct MetalIndex {
    std::string name;    // the catalogue's name, the element's symbol: "Au", "Ag", "Cu", "Al", ...
    std::string source;  // the measurement, cited
    struct Row {
        double um, n, k;  // vacuum wavelength in micrometres, the absolute index's real and imaginary parts
    };
    std::vector<Row> rows;  // increasing wavelength; linear between rows

    // n and k relative to air at air wavelength `nm` (rows held at their end values outside the table).
    double n_at(double nm) const;
    double k_at(double nm) const;
    // The table's air-wavelength range, nm.
    double min_nm() const;
    double max_nm() const;
};

// nullopt for an unknown name.
std::optional<MetalIndex> catalogue_metal(const std::string& name);
std::vector<std::string> catalogue_metal_names();

// The reflectance of a smooth conductor of relative complex index n + i k at normal incidence,
// ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2): its albedo (the AOV) and its colour at a glance.
double normal_reflectance(double n, double k);

}  // namespace spectrace
