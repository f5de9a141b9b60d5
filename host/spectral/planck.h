// Planck's law with the exact SI constants (2019 redefinition).
#pragma once

namespace spectrace {

constexpr double kSpeedOfLight = 299792458.0;      // m/s, exact
constexpr double kPlanck = 6.62607015e-34;         // J s, exact
constexpr double kBoltzmann = 1.380649e-23;        // J/K, exact
constexpr double kWienDisplacement = 2.897771955e-3;  // m K

// Spectral radiance of a black body, W m^-2 sr^-1 per metre of wavelength, at wavelength_m metres.
double planck_radiance_per_m(double wavelength_m, double kelvin);

// The same per nanometre of wavelength, at wavelength_nm: W m^-2 sr^-1 nm^-1.
double planck_radiance_per_nm(double wavelength_nm, double kelvin);

// The wavelength of the peak (Wien's displacement law), nm.
double planck_peak_nm(double kelvin);

}  // namespace spectrace
