#include "app/colors.h"

#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "util/errors.h"
#include "color/color_pipeline.h"
#include "color/hue_keeping_view.h"
#include "util/temporary_file.h"

namespace OCIO = OCIO_NAMESPACE;

namespace spectrace {

namespace {

std::string described(const char* text) {
    const std::string s = text ? text : "";
    return s.empty() ? "" : ": " + s.substr(0, s.find('\n'));
}

}  // namespace

int run_colors(const std::string& config_path) {
    const ColorPipeline color(config_path);
    const auto config = color.config();
    fmt::print("OpenColorIO config: {}\n", color.origin());
    fmt::print("\ncolour spaces (--working-space, for .exr; scene-linear ones marked *):\n");
    for (int i = 0; i < config->getNumColorSpaces(); ++i) {
        const auto cs = config->getColorSpace(config->getColorSpaceNameByIndex(i));
        const bool linear = !cs->isData() && cs->getReferenceSpaceType() == OCIO::REFERENCE_SPACE_SCENE &&
                            std::string(cs->getEncoding()) == "scene-linear";
        fmt::print("  {} {}{}\n", linear ? "*" : " ", cs->getName(), described(cs->getDescription()));
    }
    const std::string default_display = config->getDefaultDisplay();
    fmt::print("\ndisplays and views (--display, --view, for .png, .jpg, .tif; defaults marked *):\n");
    for (int d = 0; d < config->getNumDisplays(); ++d) {
        const char* display = config->getDisplay(d);
        fmt::print("  {} {}\n", display == default_display ? "*" : " ", display);
        const std::string default_view = config->getDefaultView(display);
        for (int v = 0; v < config->getNumViews(display); ++v) {
            const char* view = config->getView(display, v);
            const char* transform = config->getDisplayViewTransformName(display, view);
            const auto vt = transform && *transform ? config->getViewTransform(transform) : nullptr;
            const std::string looks = config->getDisplayViewLooks(display, view);
            fmt::print("      {} {}{}{}\n", view == default_view ? "*" : " ", view,
                       looks.empty() ? "" : fmt::format(" (looks: {})", looks), vt ? described(vt->getDescription()) : "");
        }
    }
    fmt::print("\nlooks (--look, replacing a view's own; 'none' for none):\n");
    if (config->getNumLooks() == 0) fmt::print("    (none)\n");
    for (int i = 0; i < config->getNumLooks(); ++i) {
        const auto look = config->getLook(config->getLookNameByIndex(i));
        fmt::print("    {}{}\n", look->getName(), described(look->getDescription()));
    }
    return kExitOk;
}

int write_own_config(const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError(fmt::format("--write-config {}: cannot make the folder: {}", dir, ec.message()));
    std::istringstream text(ColorPipeline::embedded_config_text());
    const auto config = OCIO::Config::CreateFromStream(text);
    const std::filesystem::path folder(dir);
    write_file_atomically((folder / "spectrace.ocio").string(), ColorPipeline::embedded_config_text());
    fmt::print("wrote {}\n", (folder / "spectrace.ocio").string());
    for (const HueKeepingLut& lut : hue_keeping_luts(config)) {
        write_file_atomically((folder / lut.file).string(), cube_text(lut));
        fmt::print("wrote {}\n", (folder / lut.file).string());
    }
    return kExitOk;
}

}  // namespace spectrace
