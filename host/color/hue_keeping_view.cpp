#include "color/hue_keeping_view.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "color/oklab.h"

namespace OCIO = OCIO_NAMESPACE;

namespace spectrace {

namespace {

// 65^3 points: hue kept within 3 degrees on spectral lines (tested); 33^3 left 8 near 470 nm.
constexpr int kLutSize = 65;
constexpr const char* kFilePrefix = "spectrace-hue-keeping-";
// Chroma up to this fraction of the display's largest at the colour's lightness and hue is left
// alone; beyond it, it is compressed smoothly towards that largest chroma (never reaching it).
constexpr double kCompressionThreshold = 0.8;

struct HueKeepingGroup {
    OCIO::ConstTransformRcPtr shaper;             // scene-linear ACES2065-1 -> the LUT's [0, 1]^3 domain
    OCIO::ConstFileTransformRcPtr file;           // the placeholder the LUT replaces
    OCIO::ConstExponentTransformRcPtr decoding;   // the LUT's values to linear light (a power)
    OCIO::ConstMatrixTransformRcPtr rgb_to_xyz;   // the display's linear RGB -> display XYZ
};

std::optional<HueKeepingGroup> hue_keeping_group(const OCIO::ConstViewTransformRcPtr& vt) {
    const auto group = OCIO::DynamicPtrCast<const OCIO::GroupTransform>(vt->getTransform(OCIO::VIEWTRANSFORM_DIR_FROM_REFERENCE));
    if (!group || group->getNumTransforms() != 4) return std::nullopt;
    const auto file = OCIO::DynamicPtrCast<const OCIO::FileTransform>(group->getTransform(1));
    const auto power = OCIO::DynamicPtrCast<const OCIO::ExponentTransform>(group->getTransform(2));
    const auto matrix = OCIO::DynamicPtrCast<const OCIO::MatrixTransform>(group->getTransform(3));
    if (!file || !power || !matrix || std::string(file->getSrc()).rfind(kFilePrefix, 0) != 0) return std::nullopt;
    return HueKeepingGroup{group->getTransform(0), file, power, matrix};
}

void apply(const OCIO::ConstConfigRcPtr& config, const OCIO::ConstTransformRcPtr& transform, OCIO::TransformDirection direction,
           std::vector<float>& rgb) {
    OCIO::PackedImageDesc desc(rgb.data(), static_cast<long>(rgb.size() / 3), 1, 3);
    config->getProcessor(transform, direction)->getDefaultCPUProcessor()->apply(desc);
}

OCIO::ConstTransformRcPtr builtin(const char* style) {
    auto t = OCIO::BuiltinTransform::Create();
    t->setStyle(style);
    return t;
}

// The ACES 1.0 SDR output transform's curve on greys: display luminance against scene luminance,
// tabulated over 30 stops (a grey of ACES2065-1 value g has luminance g).
class GreyToneCurve {
public:
    explicit GreyToneCurve(const OCIO::ConstConfigRcPtr& config) {
        std::vector<float> grey(3 * kSamples);
        for (int i = 0; i < kSamples; ++i) std::fill_n(&grey[3 * i], 3, float(std::exp2(log2_of(i))));
        apply(config, builtin("ACES-OUTPUT - ACES2065-1_to_CIE-XYZ-D65 - SDR-VIDEO_1.0"), OCIO::TRANSFORM_DIR_FORWARD, grey);
        for (int i = 0; i < kSamples; ++i) ratio_[i] = std::max(0.0, double(grey[3 * i + 1])) / std::exp2(log2_of(i));
    }
    // T(y) / y: the factor a colour of luminance y is scaled by (its darkest sample's below range).
    double scale(double y) const {
        const double x = (std::log2(std::max(y, 1e-30)) - kLow) / (kHigh - kLow) * (kSamples - 1);
        if (!(x > 0)) return ratio_[0];
        if (x >= kSamples - 1) return ratio_[kSamples - 1] * std::exp2(kHigh) / y;  // the curve's top, held
        const int i = int(x);
        const double f = x - i;
        return std::exp2(std::log2(ratio_[i] + 1e-300) * (1 - f) + std::log2(ratio_[i + 1] + 1e-300) * f);
    }

private:
    static constexpr int kSamples = 1024;
    static constexpr double kLow = -20, kHigh = 10;
    static double log2_of(int i) { return kLow + (kHigh - kLow) * i / (kSamples - 1); }
    double ratio_[kSamples];
};

double compress(double x) {
    const double t = kCompressionThreshold;
    return x <= t ? x : t + (1 - t) * std::tanh((x - t) / (1 - t));
}

// One colour: scene XYZ to the display's linear RGB in [0, 1]. lms_to_rgb is the display's
// matrix from LMS (Oklab's cone space).
oklab::Vec3 hue_keeping_map(const oklab::Vec3& xyz, const GreyToneCurve& curve, const oklab::Mat3& lms_to_rgb) {
    const double s = curve.scale(xyz[1]);
    const oklab::Vec3 lab = oklab::from_xyz({xyz[0] * s, xyz[1] * s, xyz[2] * s});
    const double lightness = std::min(lab[0], 1.0);  // brighter than white: white
    if (!(lightness > 0)) return {0, 0, 0};
    const double c = oklab::chroma(lab);
    // Along the ray of constant lightness and hue, the cube roots of LMS are base + chroma * step.
    const oklab::Mat3& k = oklab::lab_to_lms_roots();
    const double ca = c > 0 ? lab[1] / c : 0, cb = c > 0 ? lab[2] / c : 0;
    oklab::Vec3 base, step;
    for (int i = 0; i < 3; ++i) base[i] = k[i][0] * lightness, step[i] = k[i][1] * ca + k[i][2] * cb;
    const auto rgb_at = [&](double chroma) {
        oklab::Vec3 lms;
        for (int i = 0; i < 3; ++i) {
            const double root = base[i] + chroma * step[i];
            lms[i] = root * root * root;
        }
        return oklab::apply(lms_to_rgb, lms);
    };
    const auto inside = [&](double chroma) {
        const auto rgb = rgb_at(chroma);
        return std::all_of(rgb.begin(), rgb.end(), [](double v) { return v >= -1e-9 && v <= 1 + 1e-9; });
    };
    // The display's largest chroma at this lightness and hue (no display reaches Oklab chroma 1),
    // to 1e-5.
    double lo = 0, hi = 1;
    for (int i = 0; i < 17 && c > 0; ++i) (inside(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
    auto rgb = rgb_at(lo > 0 ? lo * compress(c / lo) : 0);
    for (double& v : rgb) v = std::clamp(v, 0.0, 1.0);
    return rgb;
}

oklab::Mat3 rgb_to_xyz_of(const OCIO::ConstMatrixTransformRcPtr& m) {
    double m44[16];
    m->getMatrix(m44);
    return {{{m44[0], m44[1], m44[2]}, {m44[4], m44[5], m44[6]}, {m44[8], m44[9], m44[10]}}};
}

HueKeepingLut compute_lut(const OCIO::ConstConfigRcPtr& config, const HueKeepingGroup& group, const GreyToneCurve& curve) {
    HueKeepingLut lut{group.file->getSrc(), kLutSize, std::vector<float>(3 * kLutSize * kLutSize * kLutSize)};
    const int n = kLutSize;
    for (int b = 0; b < n; ++b)
        for (int g = 0; g < n; ++g)
            for (int r = 0; r < n; ++r) {
                float* p = &lut.rgb[3 * (r + n * (g + n * b))];
                p[0] = float(r) / (n - 1), p[1] = float(g) / (n - 1), p[2] = float(b) / (n - 1);
            }
    // The grid's points back to scene-linear ACES2065-1 through the shaper, then to XYZ (colours
    // outside the spectral locus among them: the grid is a cube).
    std::vector<float> xyz = lut.rgb;
    apply(config, group.shaper, OCIO::TRANSFORM_DIR_INVERSE, xyz);
    apply(config, builtin("UTILITY - ACES-AP0_to_CIE-XYZ-D65_BFD"), OCIO::TRANSFORM_DIR_FORWARD, xyz);
    const oklab::Mat3 lms_to_rgb = oklab::multiply(oklab::inverse(rgb_to_xyz_of(group.rgb_to_xyz)), oklab::lms_to_xyz());
    double power[4];
    group.decoding->getValue(power);
    for (size_t i = 0; i < xyz.size(); i += 3) {
        const auto rgb = hue_keeping_map({xyz[i], xyz[i + 1], xyz[i + 2]}, curve, lms_to_rgb);
        for (int k = 0; k < 3; ++k) lut.rgb[i + k] = float(std::pow(rgb[k], 1.0 / power[k]));
    }
    return lut;
}

bool lut_file_found(const OCIO::ConstConfigRcPtr& config, const HueKeepingGroup& group) {
    try {
        config->getCurrentContext()->resolveFileLocation(group.file->getSrc());
        return true;
    } catch (const OCIO::Exception&) {
        return false;
    }
}

}  // namespace

std::vector<HueKeepingLut> hue_keeping_luts(const OCIO::ConstConfigRcPtr& config) {
    std::vector<HueKeepingLut> luts;
    const GreyToneCurve curve(config);
    for (int i = 0; i < config->getNumViewTransforms(); ++i)
        if (const auto group = hue_keeping_group(config->getViewTransform(config->getViewTransformNameByIndex(i))))
            luts.push_back(compute_lut(config, *group, curve));
    return luts;
}

OCIO::ConstConfigRcPtr with_hue_keeping_lut(const OCIO::ConstConfigRcPtr& config, const std::string& view_transform,
                                             bool only_where_missing) {
    const auto vt = config->getViewTransform(view_transform.c_str());
    const auto group = vt ? hue_keeping_group(vt) : std::nullopt;
    if (!group) return config;
    if (only_where_missing && lut_file_found(config, *group)) return config;  // OpenColorIO reads the file itself
    const HueKeepingLut lut = compute_lut(config, *group, GreyToneCurve(config));
    auto lut3d = OCIO::Lut3DTransform::Create(lut.size);
    lut3d->setInterpolation(OCIO::INTERP_TETRAHEDRAL);
    const int n = lut.size;
    for (int b = 0; b < n; ++b)
        for (int g = 0; g < n; ++g)
            for (int r = 0; r < n; ++r) {
                const float* p = &lut.rgb[3 * (r + n * (g + n * b))];
                lut3d->setValue(r, g, b, p[0], p[1], p[2]);
            }
    auto chain = OCIO::GroupTransform::Create();
    chain->appendTransform(group->shaper->createEditableCopy());
    chain->appendTransform(lut3d);
    chain->appendTransform(group->decoding->createEditableCopy());
    chain->appendTransform(group->rgb_to_xyz->createEditableCopy());
    auto replaced = vt->createEditableCopy();
    replaced->setTransform(chain, OCIO::VIEWTRANSFORM_DIR_FROM_REFERENCE);
    OCIO::ConfigRcPtr edited = config->createEditableCopy();
    edited->addViewTransform(replaced);  // replaces the one of the same name
    return edited;
}

std::string cube_text(const HueKeepingLut& lut) {
    std::string s = fmt::format("TITLE \"{}\"\n# spectrace hue-keeping view: ACES 1.0 SDR tone curve on luminance, Oklab hue kept,\n"
                                "# chroma compressed into the display's gamut. Input: the config's log shaper of ACES2065-1.\n"
                                "LUT_3D_SIZE {}\nDOMAIN_MIN 0 0 0\nDOMAIN_MAX 1 1 1\n",
                                lut.file, lut.size);
    for (size_t i = 0; i < lut.rgb.size(); i += 3) s += fmt::format("{:.8g} {:.8g} {:.8g}\n", lut.rgb[i], lut.rgb[i + 1], lut.rgb[i + 2]);
    return s;
}

}  // namespace spectrace
