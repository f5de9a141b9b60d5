// A spectrum as the scene describes it, evaluated on the host at any wavelength (nm). The kernels
// never see this type: the host tabulates every spectrum at each pass's lane wavelengths.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "spectral/rgb_upsampling.h"

namespace spectrace {

struct ConstantSpectrum {
    double value = 0;
};

// (nm, value) pairs with increasing nm, linear in between, held at the end values outside.
struct TabulatedSpectrum {
    std::vector<std::pair<double, double>> points;
};

// Planck's law at `kelvin`, normalised to 1 at its peak wavelength.
struct BlackbodySpectrum {
    explicit BlackbodySpectrum(double k = 6500);
    double kelvin;
    double peak_radiance;  // at the peak wavelength, computed once: every pass evaluates the spectrum anew
};

// A CIE standard illuminant (D65 from its table; A from Planck at 2856 K), 1 at 560 nm.
struct CieIlluminantSpectrum {
    enum class Which { D65, A } which = Which::D65;
};

// A linear Rec.709 triple upsampled to a smooth spectrum (rgb_upsampling.h). As a reflectance the
// spectrum is the fitted sigmoid; as an emitter it is 2 m sigmoid(rgb / 2m) times D65 normalised to
// Y = 1 (m the largest component), so (1, 1, 1) emits D65 white of luminance Y = 1.
struct RgbSpectrum {
    std::array<double, 3> rgb{0, 0, 0};
    bool emitter = false;
    SigmoidPolynomial curve;
    double curve_scale = 1;
};

// Dirac lines (lasers, sodium, mercury): (nm, integrated value) pairs. Jittered bins never hit a
// line, so every line gets a lane of its own at exactly its wavelength (WavelengthLanes); as a
// continuous spectrum it is zero.
struct LineSpectrum {
    std::vector<std::pair<double, double>> lines;
};

// Any function of wavelength computed on the host: refractive indices (ior.h), attenuation derived
// from a transmittance. `what` describes it for logs.
struct FunctionSpectrum {
    std::function<double(double)> f;
    std::string what;
};

class Spectrum {
public:
    using Kind = std::variant<ConstantSpectrum, TabulatedSpectrum, BlackbodySpectrum,
                              CieIlluminantSpectrum, RgbSpectrum, FunctionSpectrum, LineSpectrum>;

    Spectrum() : kind_(ConstantSpectrum{0}) {}
    explicit Spectrum(Kind kind, double scale = 1.0) : kind_(std::move(kind)), scale_(scale) {}

    static Spectrum constant(double v) { return Spectrum(ConstantSpectrum{v}); }
    static Spectrum from_rgb(const std::array<double, 3>& rgb, bool emitter, double scale = 1.0);

    double at(double nm) const;  // the continuous part (lines contribute nothing here)
    // The same at many wavelengths (out[i] = at(nm[i]), bit for bit), with one dispatch on the
    // kind: each pass tabulates every spectrum at 256 sets of 16 lanes.
    void at(std::span<const double> nm, std::span<double> out) const;
    // The integrated value of the lines exactly at nm (0 for continuous spectra).
    double line_value(double nm) const;
    // The wavelengths of its lines (empty for continuous spectra).
    std::vector<double> line_wavelengths() const;
    double scale() const { return scale_; }
    const Kind& kind() const { return kind_; }
    // True when the spectrum is zero at every wavelength (a constant 0 or a zero scale).
    bool is_zero() const;
    // True when the spectrum is zero everywhere in [a, b] nm: exact for constants and tables
    // (piecewise linear: the ends and the knots inside decide), sampled every 0.25 nm otherwise.
    bool is_zero_over(double a, double b) const;
    // A short description for logs, e.g. "blackbody 5800 K x 2".
    std::string describe() const;

private:
    Kind kind_;
    double scale_ = 1.0;
};

}  // namespace spectrace
