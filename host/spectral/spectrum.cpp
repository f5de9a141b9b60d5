#include "spectral/spectrum.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "spectral/cie.h"
#include "spectral/planck.h"

namespace spectrace {

namespace {

// D65 scaled so that its luminance (Y with the renderer's normalisation) is 1.
double d65_unit_luminance_at(double nm) {
    static const double k = [] {
        double y = 0;
        for (int i = 0; i <= 470; ++i) y += cie::d65_at(360.0 + i) * cie::cmf_at(360.0 + i)[1];
        // Trapezoid ends: the 1 nm sum minus half of each end sample.
        y -= 0.5 * (cie::d65_at(360.0) * cie::cmf_at(360.0)[1] + cie::d65_at(830.0) * cie::cmf_at(830.0)[1]);
        return cie::y_integral_full() / y;
    }();
    return cie::d65_at(nm) * k;
}

struct Evaluate {
    double nm;
    double operator()(const ConstantSpectrum& s) const { return s.value; }
    double operator()(const TabulatedSpectrum& s) const {
        const auto& p = s.points;
        if (nm <= p.front().first) return p.front().second;
        if (nm >= p.back().first) return p.back().second;
        const auto hi = std::upper_bound(p.begin(), p.end(), nm,
                                         [](double v, const auto& q) { return v < q.first; });
        const auto lo = hi - 1;
        const double t = (nm - lo->first) / (hi->first - lo->first);
        return lo->second + t * (hi->second - lo->second);
    }
    double operator()(const BlackbodySpectrum& s) const { return planck_radiance_per_nm(nm, s.kelvin) / s.peak_radiance; }
    double operator()(const CieIlluminantSpectrum& s) const {
        return (s.which == CieIlluminantSpectrum::Which::D65 ? cie::d65_at(nm) : cie::illuminant_a_at(nm)) /
               100.0;
    }
    double operator()(const RgbSpectrum& s) const {
        const double v = s.curve_scale * s.curve.at(nm);
        return s.emitter ? v * d65_unit_luminance_at(nm) : v;
    }
    double operator()(const FunctionSpectrum& s) const { return s.f(nm); }
    double operator()(const LineSpectrum&) const { return 0.0; }
};

}  // namespace

BlackbodySpectrum::BlackbodySpectrum(double k)
    : kelvin(k), peak_radiance(planck_radiance_per_nm(planck_peak_nm(k), k)) {}

Spectrum Spectrum::from_rgb(const std::array<double, 3>& rgb, bool emitter, double scale) {
    RgbSpectrum s;
    s.rgb = rgb;
    s.emitter = emitter;
    if (emitter) {
        const double m = std::max({rgb[0], rgb[1], rgb[2]});
        if (m <= 0) return Spectrum(ConstantSpectrum{0}, scale);
        s.curve_scale = 2 * m;
        s.curve = fit_reflectance_rgb({rgb[0] / (2 * m), rgb[1] / (2 * m), rgb[2] / (2 * m)});
    } else {
        s.curve = fit_reflectance_rgb(rgb);
    }
    return Spectrum(s, scale);
}

double Spectrum::at(double nm) const { return scale_ * std::visit(Evaluate{nm}, kind_); }

void Spectrum::at(std::span<const double> nm, std::span<double> out) const {
    std::visit(
        [&](const auto& kind) {
            using K = std::decay_t<decltype(kind)>;
            if constexpr (std::is_same_v<K, RgbSpectrum>) {
                // The curve in a loop of its own (it vectorises), then the emitter's D65: the
                // same products in the same order as at(nm).
                for (std::size_t i = 0; i < nm.size(); ++i) out[i] = kind.curve_scale * kind.curve.at(nm[i]);
                if (kind.emitter)
                    for (std::size_t i = 0; i < nm.size(); ++i) out[i] *= d65_unit_luminance_at(nm[i]);
                for (std::size_t i = 0; i < nm.size(); ++i) out[i] *= scale_;
            } else {
                for (std::size_t i = 0; i < nm.size(); ++i) out[i] = scale_ * Evaluate{nm[i]}(kind);
            }
        },
        kind_);
}

double Spectrum::line_value(double nm) const {
    const auto* l = std::get_if<LineSpectrum>(&kind_);
    if (!l) return 0.0;
    double sum = 0;
    for (const auto& [w, v] : l->lines)
        if (std::abs(w - nm) < 1e-6) sum += v;
    return scale_ * sum;
}

std::vector<double> Spectrum::line_wavelengths() const {
    std::vector<double> out;
    if (const auto* l = std::get_if<LineSpectrum>(&kind_))
        for (const auto& [w, v] : l->lines) out.push_back(w);
    return out;
}

bool Spectrum::is_zero() const {
    if (scale_ == 0) return true;
    if (const auto* c = std::get_if<ConstantSpectrum>(&kind_)) return c->value == 0;
    if (const auto* t = std::get_if<TabulatedSpectrum>(&kind_))
        return std::all_of(t->points.begin(), t->points.end(), [](const auto& p) { return p.second == 0; });
    if (const auto* r = std::get_if<RgbSpectrum>(&kind_))
        return r->emitter && r->rgb[0] <= 0 && r->rgb[1] <= 0 && r->rgb[2] <= 0;
    if (const auto* l = std::get_if<LineSpectrum>(&kind_))
        return std::all_of(l->lines.begin(), l->lines.end(), [](const auto& p) { return p.second == 0; });
    return false;
}

bool Spectrum::is_zero_over(double a, double b) const {
    if (is_zero() || std::holds_alternative<LineSpectrum>(kind_)) return true;  // lines have their own lanes
    if (std::holds_alternative<ConstantSpectrum>(kind_)) return false;
    if (at(a) != 0 || at(b) != 0) return false;
    if (const auto* t = std::get_if<TabulatedSpectrum>(&kind_)) {
        for (const auto& [nm, v] : t->points)
            if (nm > a && nm < b && v != 0) return false;
        return true;
    }
    for (double nm = a; nm < b; nm += 0.25)
        if (at(nm) != 0) return false;
    return true;
}

std::string Spectrum::describe() const {
    struct Describe {
        std::string operator()(const ConstantSpectrum& s) const { return fmt::format("constant {}", s.value); }
        std::string operator()(const TabulatedSpectrum& s) const {
            return fmt::format("table of {} points", s.points.size());
        }
        std::string operator()(const BlackbodySpectrum& s) const { return fmt::format("blackbody {} K", s.kelvin); }
        std::string operator()(const CieIlluminantSpectrum& s) const {
            return s.which == CieIlluminantSpectrum::Which::D65 ? "CIE D65" : "CIE A";
        }
        std::string operator()(const RgbSpectrum& s) const {
            return fmt::format("rgb ({}, {}, {})", s.rgb[0], s.rgb[1], s.rgb[2]);
        }
        std::string operator()(const FunctionSpectrum& s) const { return s.what; }
        std::string operator()(const LineSpectrum& s) const { return fmt::format("{} lines", s.lines.size()); }
    };
    std::string d = std::visit(Describe{}, kind_);
    if (scale_ != 1.0) d += fmt::format(" x {}", scale_);
    return d;
}

}  // namespace spectrace
