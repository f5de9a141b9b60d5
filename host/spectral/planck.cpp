#include "spectral/planck.h"

#include <cmath>

namespace spectrace {

double planck_radiance_per_m(double wavelength_m, double kelvin) {
    const double l = wavelength_m;
    const double x = kPlanck * kSpeedOfLight / (l * kBoltzmann * kelvin);
    // expm1 keeps the long-wavelength (Rayleigh-Jeans) end accurate.
    return 2.0 * kPlanck * kSpeedOfLight * kSpeedOfLight / (l * l * l * l * l) / std::expm1(x);
}

double planck_radiance_per_nm(double wavelength_nm, double kelvin) {
    return planck_radiance_per_m(wavelength_nm * 1e-9, kelvin) * 1e-9;
}

double planck_peak_nm(double kelvin) { return kWienDisplacement / kelvin * 1e9; }

}  // namespace spectrace
