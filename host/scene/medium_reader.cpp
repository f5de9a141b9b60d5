#include "scene/medium_reader.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "scene/spectrum_reader.h"

namespace spectrace {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> numbers(const JsonReader& r, std::size_t min_count) {
    const std::size_t n = r.array_size();
    if (n < min_count) r.fail(fmt::format("an array of at least {} numbers", min_count));
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(r.at(i).number());
    return out;
}

}  // namespace

IorModel read_ior(const JsonReader& r) {
    IorModel m;
    if (r.value().is_number()) {
        m.value = r.number_in(0, kInf, true);
        m.name = fmt::format("constant {}", m.value);
        return m;
    }
    if (!r.value().is_object()) r.fail("an index: a number or an object with one of catalogue, cauchy, sellmeier, abbe, table");
    r.expect_object({"catalogue", "cauchy", "sellmeier", "abbe", "table"});
    if (r.value().size() != 1) r.fail("an index object with exactly one of catalogue, cauchy, sellmeier, abbe, table");
    if (auto c = r.find("catalogue")) {
        const std::string name = c->string();
        if (auto g = catalogue_glass(name)) return *g;
        std::string list;
        for (const auto& n : catalogue_names()) list += (list.empty() ? "\"" : ", \"") + n + "\"";
        c->fail("a catalogue name (" + list + ")");
    }
    if (auto c = r.find("cauchy")) {
        m.kind = IorModel::Kind::Cauchy;
        m.b = numbers(*c, 1);
        m.name = "Cauchy";
        return m;
    }
    if (auto s = r.find("sellmeier")) {
        s->expect_object({"form", "B", "C"});
        const std::string form = s->at("form").string();
        if (form != "A" && form != "B") s->at("form").fail("\"A\" (C in um^2) or \"B\" (C in um)");
        m.kind = form == "A" ? IorModel::Kind::SellmeierA : IorModel::Kind::SellmeierB;
        m.b = numbers(s->at("B"), 1);
        m.c = numbers(s->at("C"), 1);
        if (m.c.size() != m.b.size()) s->at("C").fail(fmt::format("{} coefficients, as many as B", m.b.size()));
        m.name = fmt::format("Sellmeier form {}", form);
        return m;
    }
    if (auto a = r.find("abbe")) {
        a->expect_object({"nd", "vd"});
        m.kind = IorModel::Kind::AbbeNd;
        m.value = a->at("nd").number_in(1, kInf);
        m.abbe = a->at("vd").number_in(0, kInf, true);
        m.name = fmt::format("nd {} Vd {}", m.value, m.abbe);
        return m;
    }
    const JsonReader t = r.at("table");
    m.kind = IorModel::Kind::Table;
    for (std::size_t i = 0; i < t.array_size(); ++i) {
        const JsonReader p = t.at(i);
        if (p.array_size() != 2) p.fail("a [nm, n] pair");
        const double nm = p.at(std::size_t{0}).number_in(0, kInf, true);
        if (!m.table.empty() && nm <= m.table.back().first) p.at(std::size_t{0}).fail("a wavelength greater than the previous row's");
        m.table.emplace_back(nm, p.at(std::size_t{1}).number_in(0, kInf, true));
    }
    if (m.table.empty()) t.fail("a table of at least one [nm, n] pair");
    m.name = "table";
    return m;
}

Medium read_medium(const JsonReader& r, const std::string& name) {
    Medium m;
    m.name = name;
    m.ior = read_ior(r.at("ior"));
    const bool att = r.has("attenuation"), trans = r.has("transmittance");
    if (att && trans) r.at("transmittance").fail("either attenuation or transmittance, not both");
    if (att) m.attenuation = read_spectrum(r.at("attenuation"), SpectrumRole::Emission);
    if (trans) {
        const JsonReader t = r.at("transmittance");
        t.expect_object({"spectrum", "distance"});
        const Spectrum s = read_spectrum(t.at("spectrum"), SpectrumRole::Reflectance);
        const double d = t.at("distance").number_in(0, kInf, true);
        // T = exp(-sigma d)  =>  sigma = -ln T / d (per metre); T = 0 is capped at 1e-30.
        m.attenuation = Spectrum(FunctionSpectrum{[s, d](double nm) { return -std::log(std::max(s.at(nm), 1e-30)) / d; },
                                                  fmt::format("transmittance over {} m", d)});
    }
    return m;
}

void validate_media(const Scene& scene, const std::vector<std::string>& where) {
    for (std::size_t i = 0; i < scene.media.size(); ++i) {
        const Medium& m = scene.media[i];
        if (auto p = check_ior(m.ior, scene.spectral.min_nm, scene.spectral.max_nm))
            throw InputError(fmt::format("{}: {}: expected a refractive index that is finite and >= 1 over the "
                                         "spectral range {}-{} nm: {}",
                                         scene.source, where[i], scene.spectral.min_nm, scene.spectral.max_nm, p->what));
    }
}

}  // namespace spectrace
