#include "scene/spectrum_reader.h"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

namespace spectrace {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double value_max(SpectrumRole role) { return role == SpectrumRole::Reflectance ? 1.0 : kInf; }

}  // namespace

void check_emission_range(const JsonReader& where, const Spectrum& s) {
    double peak = 0;
    for (double nm = 360; nm <= 830; nm += 0.5) peak = std::max(peak, s.at(nm));
    for (double nm : s.line_wavelengths()) peak = std::max(peak, s.line_value(nm));
    if (!(peak <= kMaxEmission))
        where.fail(fmt::format("an emission of at most {:g} at every wavelength (the float32 kernels hold values up to "
                               "about 3.4e38, and light is multiplied on its way); this one peaks at {:g}",
                               kMaxEmission, peak));
}

Spectrum read_spectrum(const JsonReader& r, SpectrumRole role) {
    Spectrum s = read_spectrum_value(r, role);
    if (role == SpectrumRole::Emission) check_emission_range(r, s);
    return s;
}

Spectrum read_spectrum_value(const JsonReader& r, SpectrumRole role) {
    const double vmax = value_max(role);
    if (r.value().is_number()) return Spectrum::constant(r.number_in(0, vmax));
    if (!r.value().is_object())
        r.fail("a spectrum: a number or an object with one of constant, table, blackbody, illuminant, rgb");
    r.expect_object({"constant", "table", "blackbody", "illuminant", "rgb", "lines", "scale"});
    int forms = 0;
    for (const char* k : {"constant", "table", "blackbody", "illuminant", "rgb", "lines"}) forms += r.has(k) ? 1 : 0;
    if (forms != 1) r.fail("a spectrum object with exactly one of constant, table, blackbody, illuminant, rgb, lines");
    const double scale = r.number_or("scale", 1.0, 0, kInf);

    if (auto c = r.find("constant")) return Spectrum(ConstantSpectrum{c->number_in(0, vmax)}, scale);
    if (auto t = r.find("table")) {
        TabulatedSpectrum table;
        const std::size_t n = t->array_size();
        if (n < 1) t->fail("a table of at least one [nm, value] pair");
        for (std::size_t i = 0; i < n; ++i) {
            const JsonReader p = t->at(i);
            if (p.array_size() != 2) p.fail("a [nm, value] pair");
            const double nm = p.at(std::size_t{0}).number_in(0, kInf, true);
            const double v = p.at(std::size_t{1}).number_in(0, vmax);
            if (!table.points.empty() && nm <= table.points.back().first)
                p.at(std::size_t{0}).fail("a wavelength greater than the previous row's");
            table.points.emplace_back(nm, v);
        }
        return Spectrum(table, scale);
    }
    if (auto l = r.find("lines")) {
        if (role != SpectrumRole::Emission) l->fail("lines only for emitters (reflectances and indices are continuous spectra)");
        LineSpectrum lines;
        for (std::size_t i = 0; i < l->array_size(); ++i) {
            const JsonReader p = l->at(i);
            if (p.array_size() != 2) p.fail("a [nm, value] pair");
            lines.lines.emplace_back(p.at(std::size_t{0}).number_in(360, 830), p.at(std::size_t{1}).number_in(0, kInf));
        }
        if (lines.lines.empty()) l->fail("at least one [nm, value] line");
        return Spectrum(lines, scale);
    }
    if (auto b = r.find("blackbody")) return Spectrum(BlackbodySpectrum{b->number_in(0, 1e6, true)}, scale);
    if (auto i = r.find("illuminant")) {
        const std::string name = i->string();
        if (name == "D65") return Spectrum(CieIlluminantSpectrum{CieIlluminantSpectrum::Which::D65}, scale);
        if (name == "A") return Spectrum(CieIlluminantSpectrum{CieIlluminantSpectrum::Which::A}, scale);
        i->fail("\"D65\" or \"A\"");
    }
    const JsonReader rgb = r.at("rgb");
    const auto t = rgb.triple();
    for (std::size_t k = 0; k < 3; ++k) rgb.at(k).number_in(0, vmax);
    return Spectrum::from_rgb(t, role == SpectrumRole::Emission, scale);
}

}  // namespace spectrace
