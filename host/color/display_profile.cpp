#include "color/display_profile.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>
#include <lcms2.h>

#include "spectral/cie.h"

namespace spectrace {

namespace {

// The probes: a ramp of kSteps values from 0 to 1 on grey and on each channel alone, then
// kChecks mixed colours that test the model.
constexpr int kSteps = 256, kChecks = 64;
enum Ramp { kGrey = 0, kRed = 1, kGreen = 2, kBlue = 3 };

using Xyz = std::array<double, 3>;
using Profile = std::unique_ptr<void, decltype(&cmsCloseProfile)>;
using Curve = std::unique_ptr<cmsToneCurve, decltype(&cmsFreeToneCurve)>;

double ramp_value(int i) { return static_cast<double>(i) / (kSteps - 1); }

Xyz probe_xyz(const std::vector<float>& xyz, int probe) {
    const auto p = static_cast<std::size_t>(probe) * 3;
    return {xyz[p], xyz[p + 1], xyz[p + 2]};
}

void set_text(cmsHPROFILE profile, cmsTagSignature tag, const std::string& text) {
    cmsMLU* mlu = cmsMLUalloc(nullptr, 1);
    cmsMLUsetASCII(mlu, "en", "US", text.c_str());
    cmsWriteTag(profile, tag, mlu);
    cmsMLUfree(mlu);
}

// The sRGB decoding (srgb_decode) as Little CMS's parametric curve type 4.
constexpr double kSrgbParams[5] = {2.4, 1.0 / 1.055, 0.055 / 1.055, 1.0 / 12.92, 0.04045};

double max_error(const std::vector<double>& curve, double (*model)(double, double), double parameter) {
    double e = 0;
    for (int i = 0; i < kSteps; ++i) e = std::max(e, std::abs(curve[static_cast<std::size_t>(i)] - model(ramp_value(i), parameter)));
    return e;
}

// One channel's decoding curve: sRGB's or a power where one fits within 2e-4, else the table.
Curve fit_curve(const std::vector<double>& curve, bool* is_srgb) {
    *is_srgb = max_error(curve, [](double v, double) { return srgb_decode(v); }, 0) < 2e-4;
    if (*is_srgb) return Curve(cmsBuildParametricToneCurve(nullptr, 4, kSrgbParams), &cmsFreeToneCurve);
    const double mid = curve[kSteps / 2];
    if (mid > 0 && mid < 1) {
        const double gamma = std::log(mid) / std::log(ramp_value(kSteps / 2));
        if (max_error(curve, [](double v, double g) { return std::pow(v, g); }, gamma) < 2e-4)
            return Curve(cmsBuildGamma(nullptr, gamma), &cmsFreeToneCurve);
    }
    std::vector<float> table(curve.begin(), curve.end());
    return Curve(cmsBuildTabulatedToneCurveFloat(nullptr, kSteps, table.data()), &cmsFreeToneCurve);
}

std::vector<unsigned char> save_profile(cmsHPROFILE profile, const std::string& description) {
    cmsUInt32Number size = 0;
    cmsSaveProfileToMem(profile, nullptr, &size);
    std::vector<unsigned char> bytes(size);
    if (!cmsSaveProfileToMem(profile, bytes.data(), &size))
        throw std::runtime_error("Little CMS could not write the " + description + " profile");
    // The header's creation date (bytes 24-35, six big-endian uint16) is fixed, so that the same
    // render writes the same file (Little CMS puts the clock there).
    const std::uint16_t date[6] = {2026, 1, 1, 0, 0, 0};
    for (int i = 0; i < 6; ++i) {
        bytes[24 + 2 * i] = static_cast<unsigned char>(date[i] >> 8);
        bytes[25 + 2 * i] = static_cast<unsigned char>(date[i] & 0xff);
    }
    return bytes;
}

bool near(const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return std::abs(a[0] - b[0]) < 5e-4 && std::abs(a[1] - b[1]) < 5e-4;
}

}  // namespace

double srgb_decode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

const std::vector<float>& display_profile_probes() {
    static const std::vector<float> probes = [] {
        std::vector<float> p;
        for (int ramp = kGrey; ramp <= kBlue; ++ramp)
            for (int i = 0; i < kSteps; ++i) {
                const auto v = static_cast<float>(ramp_value(i));
                p.insert(p.end(), {ramp == kGrey || ramp == kRed ? v : 0.f, ramp == kGrey || ramp == kGreen ? v : 0.f,
                                   ramp == kGrey || ramp == kBlue ? v : 0.f});
            }
        // Mixed colours from a fixed low-discrepancy walk (the golden ratio's fractional parts).
        double u = 0.5;
        for (int i = 0; i < 3 * kChecks; ++i) p.push_back(static_cast<float>(u = std::fmod(u + 0.6180339887498949, 1.0)));
        return p;
    }();
    return probes;
}

std::optional<DisplayProfile> fit_display_profile(const std::vector<float>& xyz, const std::string& description,
                                                  std::string* why_not) {
    auto refuse = [&](const std::string& why) {
        if (why_not) *why_not = why;
        return std::nullopt;
    };
    if (xyz.size() != display_profile_probes().size()) return refuse("the display's transform gave no values");
    const Xyz white = probe_xyz(xyz, kGrey * kSteps + kSteps - 1);
    if (!(std::abs(white[1] - 1) < 1e-2))
        return refuse(fmt::format("its encoded white is Y = {:.4g} of the reference white, an HDR encoding (PQ, HLG) that "
                                  "an ICC display profile cannot describe",
                                  white[1]));
    // Primaries, and each channel's curve from its own ramp (its Y over the primary's Y).
    std::array<Xyz, 3> primary;
    std::array<std::vector<double>, 3> curves;
    for (int c = 0; c < 3; ++c) {
        primary[static_cast<std::size_t>(c)] = probe_xyz(xyz, (kRed + c) * kSteps + kSteps - 1);
        const double y = primary[static_cast<std::size_t>(c)][1];
        if (!(y > 0)) return refuse("a primary has no luminance");
        for (int i = 0; i < kSteps; ++i) curves[static_cast<std::size_t>(c)].push_back(probe_xyz(xyz, (kRed + c) * kSteps + i)[1] / y);
    }
    // The model, XYZ = sum over channels of curve(value) x primary, on the grey ramp and the mixes.
    auto curve_at = [&](int c, double v) {
        const double x = std::clamp(v, 0.0, 1.0) * (kSteps - 1);
        const auto i = std::min(static_cast<std::size_t>(x), static_cast<std::size_t>(kSteps - 2));
        const auto& t = curves[static_cast<std::size_t>(c)];
        return t[i] + (x - static_cast<double>(i)) * (t[i + 1] - t[i]);
    };
    const std::vector<float>& probes = display_profile_probes();
    double worst = 0;
    for (int p = 0; p < 4 * kSteps + kChecks; ++p) {
        if (p >= kRed * kSteps && p < 4 * kSteps) continue;  // the channels' own ramps define the curves
        const Xyz got = probe_xyz(xyz, p);
        for (int k = 0; k < 3; ++k) {
            double want = 0;
            for (int c = 0; c < 3; ++c)
                want += curve_at(c, probes[static_cast<std::size_t>(3 * p + c)]) * primary[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)];
            worst = std::max(worst, std::abs(got[static_cast<std::size_t>(k)] - want));
        }
    }
    if (!(worst < 1e-3))
        return refuse(fmt::format("its encoding is not a matrix with a curve per channel (off by {:.3g} of white, as where "
                                  "HLG's system gamma mixes the channels)",
                                  worst));
    DisplayProfile out;
    out.description = description;
    const auto w = cie::chromaticity(white);
    const cmsCIExyY white_xyy{w[0], w[1], 1.0};
    cmsCIExyYTRIPLE primaries_xyy;
    cmsCIExyY* slots[3] = {&primaries_xyy.Red, &primaries_xyy.Green, &primaries_xyy.Blue};
    std::array<Curve, 3> fitted{Curve(nullptr, &cmsFreeToneCurve), Curve(nullptr, &cmsFreeToneCurve),
                                Curve(nullptr, &cmsFreeToneCurve)};
    bool srgb_curves = true;
    for (std::size_t c = 0; c < 3; ++c) {
        const auto xy = cie::chromaticity(primary[c]);
        *slots[c] = {xy[0], xy[1], 1.0};
        bool srgb = false;
        fitted[c] = fit_curve(curves[c], &srgb);
        srgb_curves = srgb_curves && srgb;
    }
    out.is_srgb = srgb_curves && near(w, {0.3127, 0.3290}) && near(cie::chromaticity(primary[0]), {0.64, 0.33}) &&
                  near(cie::chromaticity(primary[1]), {0.30, 0.60}) && near(cie::chromaticity(primary[2]), {0.15, 0.06});
    cmsToneCurve* trc[3] = {fitted[0].get(), fitted[1].get(), fitted[2].get()};
    Profile profile(cmsCreateRGBProfile(&white_xyy, &primaries_xyy, trc), &cmsCloseProfile);
    if (!profile) throw std::runtime_error("Little CMS could not build the " + description + " profile");
    set_text(profile.get(), cmsSigProfileDescriptionTag, description);
    set_text(profile.get(), cmsSigCopyrightTag, "No copyright, use freely");
    out.icc = save_profile(profile.get(), description);
    return out;
}

std::string icc_description(const std::vector<unsigned char>& icc) {
    Profile profile(cmsOpenProfileFromMem(icc.data(), static_cast<cmsUInt32Number>(icc.size())), &cmsCloseProfile);
    if (!profile) return "";
    char text[256] = {0};
    cmsGetProfileInfoASCII(profile.get(), cmsInfoDescription, "en", "US", text, sizeof text);
    return text;
}

}  // namespace spectrace
