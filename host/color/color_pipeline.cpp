#include "color/color_pipeline.h"

#include <cstdlib>
#include <sstream>

#include <fmt/format.h>

#include "color/hue_keeping_view.h"
#include "util/embedded_file.h"
#include "util/errors.h"

namespace OCIO = OCIO_NAMESPACE;

namespace spectrace {

namespace {

std::string join_names(int count, const std::function<const char*(int)>& name) {
    std::string s;
    for (int i = 0; i < count; ++i) s += (i ? ", " : "") + fmt::format("\"{}\"", name(i));
    return s;
}

// OpenColorIO 2.2 brought built-in configs named ocio://...; the linked library may predate them,
// and then reads such a name as a file that is not there.
void refuse_builtin_config_name(const std::string& name, const std::string& origin) {
#if OCIO_VERSION_HEX < 0x02020000
    if (name.rfind("ocio://", 0) == 0)
        throw InputError(fmt::format("OpenColorIO config {}: ocio:// names the built-in configs of OpenColorIO 2.2 and "
                                     "later; spectrace is linked with OpenColorIO {}, which has none: name a config "
                                     "file instead (the ACES configs are released as .ocio files)",
                                     origin, OCIO_VERSION_FULL_STR));
#else
    (void)name;
    (void)origin;
#endif
}

}  // namespace

ColorPipeline::ColorPipeline(const std::string& config_path) : ColorPipeline(config_path, true) {}

ColorPipeline ColorPipeline::embedded() { return ColorPipeline("", false); }

ColorPipeline::ColorPipeline(const std::string& config_path, bool environment) {
    const char* env = environment ? std::getenv("OCIO") : nullptr;
    if (!config_path.empty()) refuse_builtin_config_name(config_path, config_path);
    else if (env && *env) refuse_builtin_config_name(env, fmt::format("$OCIO ({})", env));
    try {
        if (!config_path.empty()) {
            config_ = OCIO::Config::CreateFromFile(config_path.c_str());
            origin_ = config_path;
        } else if (env && *env) {
            origin_ = fmt::format("$OCIO ({})", env);  // named before loading, so a failure says where it came from
            config_ = OCIO::Config::CreateFromEnv();
        } else {
            std::istringstream text(embedded_config_text());
            config_ = OCIO::Config::CreateFromStream(text);
            origin_ = "embedded spectrace.ocio";
            embedded_ = true;
        }
        config_->validate();
    } catch (const OCIO::Exception& e) {
        throw InputError(fmt::format("OpenColorIO config {}: {}", config_path.empty() ? origin_ : config_path, e.what()));
    }
    const auto cs = config_->getColorSpace("aces_interchange");
    if (!cs)
        throw InputError(fmt::format("OpenColorIO config {} has no aces_interchange role: spectrace needs it to bring "
                                     "CIE XYZ into the config",
                                     origin_));
    interchange_ = cs->getName();
}

std::vector<float> ColorPipeline::xyz_to_aces(const std::vector<float>& xyz) const {
    auto to_aces = OCIO::BuiltinTransform::Create();
    to_aces->setStyle("UTILITY - ACES-AP0_to_CIE-XYZ-D65_BFD");
    to_aces->setDirection(OCIO::TRANSFORM_DIR_INVERSE);
    std::vector<float> out = xyz;
    apply(config_->getProcessor(to_aces), out);
    return out;
}

void ColorPipeline::apply(OCIO::ConstProcessorRcPtr processor, std::vector<float>& rgb) const {
    // Built even for no pixels: checking an output before the render builds what it will need.
    const auto cpu = processor->getOptimizedCPUProcessor(OCIO::OPTIMIZATION_DEFAULT);
    if (rgb.empty()) return;
    OCIO::PackedImageDesc desc(rgb.data(), static_cast<long>(rgb.size() / 3), 1, 3);
    cpu->apply(desc);
}

std::vector<float> ColorPipeline::xyz_to_colorspace(const std::vector<float>& xyz, const std::string& colorspace) const {
    if (!config_->getColorSpace(colorspace.c_str()))
        throw InputError(fmt::format("colour space \"{}\" is not in the OpenColorIO config {} (it has: {})", colorspace,
                                     origin_, join_names(config_->getNumColorSpaces(), [&](int i) {
                                         return config_->getColorSpaceNameByIndex(i);
                                     })));
    std::vector<float> out = xyz_to_aces(xyz);
    try {
        apply(config_->getProcessor(interchange_.c_str(), colorspace.c_str()), out);
    } catch (const OCIO::Exception& e) {
        throw InputError(fmt::format("OpenColorIO config {}: colour space \"{}\": {}", origin_, colorspace, e.what()));
    }
    return out;
}

std::vector<float> ColorPipeline::colorspace_to_xyz(const std::vector<float>& rgb, const std::string& colorspace) const {
    xyz_to_colorspace({}, colorspace);  // throws for an unknown name
    std::vector<float> out = rgb;
    apply(config_->getProcessor(colorspace.c_str(), interchange_.c_str()), out);
    auto to_xyz = OCIO::BuiltinTransform::Create();
    to_xyz->setStyle("UTILITY - ACES-AP0_to_CIE-XYZ-D65_BFD");
    apply(config_->getProcessor(to_xyz), out);
    return out;
}

DisplayChoice ColorPipeline::resolve(const DisplayChoice& c) const {
    DisplayChoice r = c;
    if (r.display.empty()) r.display = config_->getDefaultDisplay();
    bool found = false;
    for (int i = 0; i < config_->getNumDisplays(); ++i) found |= r.display == config_->getDisplay(i);
    if (!found)
        throw InputError(fmt::format("display \"{}\" is not in the OpenColorIO config {} (it has: {})", r.display, origin_,
                                     join_names(config_->getNumDisplays(), [&](int i) { return config_->getDisplay(i); })));
    if (r.view.empty()) r.view = config_->getDefaultView(r.display.c_str());
    found = false;
    const int views = config_->getNumViews(r.display.c_str());
    for (int i = 0; i < views; ++i) found |= r.view == config_->getView(r.display.c_str(), i);
    if (!found)
        throw InputError(fmt::format("view \"{}\" is not a view of display \"{}\" (it has: {})", r.view, r.display,
                                     join_names(views, [&](int i) { return config_->getView(r.display.c_str(), i); })));
    if (!r.look.empty() && r.look != "none" && !config_->getLook(r.look.c_str()))
        throw InputError(fmt::format("look \"{}\" is not in the OpenColorIO config {} (it has: {})", r.look, origin_,
                                     join_names(config_->getNumLooks(), [&](int i) { return config_->getLookNameByIndex(i); })));
    return r;
}

std::vector<float> ColorPipeline::xyz_to_display(const std::vector<float>& xyz, const DisplayChoice& choice) const {
    std::vector<float> out = xyz_to_display_unclipped(xyz, choice);
    for (float& v : out) v = std::isfinite(v) ? std::min(1.0f, std::max(0.0f, v)) : 0.0f;
    return out;
}

std::vector<float> ColorPipeline::xyz_to_display_unclipped(const std::vector<float>& xyz, const DisplayChoice& choice) const {
    const DisplayChoice c = resolve(choice);
    // spectrace's hue-keeping LUTs are computed when a view first needs one: always for the
    // embedded config, and for a copy of spectrace.ocio whose folder lacks the .cube files.
    config_ = with_hue_keeping_lut(config_, config_->getDisplayViewTransformName(c.display.c_str(), c.view.c_str()), !embedded_);
    auto dvt = OCIO::DisplayViewTransform::Create();
    dvt->setSrc(interchange_.c_str());
    dvt->setDisplay(c.display.c_str());
    dvt->setView(c.view.c_str());
    auto pipeline = OCIO::LegacyViewingPipeline::Create();
    pipeline->setDisplayViewTransform(dvt);
    if (!c.look.empty()) {
        pipeline->setLooksOverrideEnabled(true);
        pipeline->setLooksOverride(c.look == "none" ? "" : c.look.c_str());
    }
    std::vector<float> out = xyz_to_aces(xyz);
    try {
        apply(pipeline->getProcessor(config_, config_->getCurrentContext()), out);
    } catch (const OCIO::Exception& e) {
        throw InputError(fmt::format("OpenColorIO config {}: view \"{}\" of display \"{}\"{}: {}", origin_, c.view, c.display,
                                     c.look.empty() ? "" : fmt::format(" with look \"{}\"", c.look), e.what()));
    }
    return out;
}

std::optional<std::vector<float>> ColorPipeline::display_encoding_to_xyz(const std::vector<float>& encoded,
                                                                          const DisplayChoice& choice,
                                                                          std::string* why_not) const {
    const DisplayChoice c = resolve(choice);
    std::string name = config_->getDisplayViewColorSpaceName(c.display.c_str(), c.view.c_str());
    if (name == OCIO::OCIO_VIEW_USE_DISPLAY_NAME) name = c.display;
    const OCIO::ConstColorSpaceRcPtr space = config_->getColorSpace(name.c_str());
    if (!space || space->getReferenceSpaceType() != OCIO::REFERENCE_SPACE_DISPLAY) {
        if (why_not) *why_not = fmt::format("the view's colour space \"{}\" is not display-referred", name);
        return std::nullopt;
    }
    // To the display reference (CIE XYZ D65 in ACES configs): the space's own transform to it, else
    // its transform from it run backwards; a space with neither is the reference itself.
    std::vector<float> out = encoded;
    try {
        if (auto to = space->getTransform(OCIO::COLORSPACE_DIR_TO_REFERENCE)) {
            apply(config_->getProcessor(to), out);
        } else if (auto from = space->getTransform(OCIO::COLORSPACE_DIR_FROM_REFERENCE)) {
            apply(config_->getProcessor(from, OCIO::TRANSFORM_DIR_INVERSE), out);
        }
    } catch (const OCIO::Exception& e) {
        if (why_not) *why_not = fmt::format("the display colour space \"{}\" cannot be inverted ({})", name, e.what());
        return std::nullopt;
    }
    return out;
}

}  // namespace spectrace

namespace spectrace {

const std::vector<EmbeddedFile>& embedded_color_files();  // generated from host/color/

const char* ColorPipeline::embedded_config_text() {
    for (const auto& f : embedded_color_files())
        if (std::string(f.path) == "spectrace.ocio") return f.text;
    return "";
}

}  // namespace spectrace
