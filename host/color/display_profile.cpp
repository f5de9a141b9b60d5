#include "color/display_profile.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>

#include <lcms2.h>

namespace spectrace {

namespace {

struct Primaries {
    std::array<double, 2> red, green, blue;
};
constexpr Primaries kRec709{{0.640, 0.330}, {0.300, 0.600}, {0.150, 0.060}};
constexpr Primaries kP3{{0.680, 0.320}, {0.265, 0.690}, {0.150, 0.060}};
constexpr std::array<double, 2> kD65{0.3127, 0.3290};

bool contains(std::string text, std::string part) {
    auto lower = [](std::string s) {
        std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
        return s;
    };
    return lower(std::move(text)).find(lower(std::move(part))) != std::string::npos;
}

using Profile = std::unique_ptr<void, decltype(&cmsCloseProfile)>;
using Curve = std::unique_ptr<cmsToneCurve, decltype(&cmsFreeToneCurve)>;

void set_text(cmsHPROFILE profile, cmsTagSignature tag, const std::string& text) {
    cmsMLU* mlu = cmsMLUalloc(nullptr, 1);
    cmsMLUsetASCII(mlu, "en", "US", text.c_str());
    cmsWriteTag(profile, tag, mlu);
    cmsMLUfree(mlu);
}

// An RGB display profile: primaries and white (D65) with one transfer curve for all channels.
std::vector<unsigned char> rgb_profile(const Primaries& p, cmsToneCurve* curve, const std::string& description) {
    const cmsCIExyY white{kD65[0], kD65[1], 1.0};
    const cmsCIExyYTRIPLE primaries{{p.red[0], p.red[1], 1.0}, {p.green[0], p.green[1], 1.0}, {p.blue[0], p.blue[1], 1.0}};
    cmsToneCurve* curves[3] = {curve, curve, curve};
    Profile profile(cmsCreateRGBProfile(&white, &primaries, curves), &cmsCloseProfile);
    if (!profile) throw std::runtime_error("Little CMS could not build the " + description + " profile");
    set_text(profile.get(), cmsSigProfileDescriptionTag, description);
    set_text(profile.get(), cmsSigCopyrightTag, "No copyright, use freely");
    cmsUInt32Number size = 0;
    cmsSaveProfileToMem(profile.get(), nullptr, &size);
    std::vector<unsigned char> bytes(size);
    if (!cmsSaveProfileToMem(profile.get(), bytes.data(), &size))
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

// The sRGB transfer function (IEC 61966-2-1), Little CMS's parametric curve type 4.
Curve srgb_curve() {
    const double params[5] = {2.4, 1.0 / 1.055, 0.055 / 1.055, 1.0 / 12.92, 0.04045};
    return Curve(cmsBuildParametricToneCurve(nullptr, 4, params), &cmsFreeToneCurve);
}

}  // namespace

std::optional<DisplayProfile> display_profile(const std::string& display) {
    DisplayProfile out;
    if (contains(display, "P3")) {
        out.description = "Display P3 (P3-D65 primaries, sRGB transfer), spectrace";
        out.icc = rgb_profile(kP3, srgb_curve().get(), out.description);
    } else if (contains(display, "1886")) {
        // BT.1886 with a zero black level: a pure 2.4 power.
        out.description = "Rec.1886 Rec.709 (BT.709 primaries, 2.4 power), spectrace";
        const Curve gamma(cmsBuildGamma(nullptr, 2.4), &cmsFreeToneCurve);
        out.icc = rgb_profile(kRec709, gamma.get(), out.description);
    } else if (contains(display, "sRGB")) {
        out.description = "sRGB IEC61966-2.1 (BT.709 primaries, sRGB transfer), spectrace";
        out.is_srgb = true;
        out.icc = rgb_profile(kRec709, srgb_curve().get(), out.description);
    } else {
        return std::nullopt;
    }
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
