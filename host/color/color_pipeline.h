// Colour management with OpenColorIO. The renderer's native result is scene-linear CIE XYZ (D65);
// it enters any config by the inverse of the built-in "UTILITY - ACES-AP0_to_CIE-XYZ-D65_BFD"
// (reaching ACES2065-1) and the config's aces_interchange role, so it works with spectrace's own
// config (embedded, see spectrace.ocio) and with any ACES-based config the user names.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <OpenColorIO/OpenColorIO.h>

namespace spectrace {

struct DisplayChoice {
    std::string display;  // "" = the config's default display
    std::string view;     // "" = the display's default view
    std::string look;     // "" = the view's own looks; "none" = no look; else a look name
};

class ColorPipeline {
    // `environment`: whether $OCIO counts when config_path is "".
    ColorPipeline(const std::string& config_path, bool environment);

public:
    // config_path "" = $OCIO when set, else spectrace's embedded config.
    explicit ColorPipeline(const std::string& config_path = "");
    // Spectrace's embedded config whatever $OCIO says: what defaults that name its own colour
    // spaces convert through (an 8-bit texture's "sRGB - Texture").
    static ColorPipeline embedded();

    // Where the config came from, e.g. "embedded spectrace.ocio" or a path.
    const std::string& origin() const { return origin_; }
    OCIO_NAMESPACE::ConstConfigRcPtr config() const { return config_; }

    // Scene-linear XYZ (3 floats per pixel) to a colour space of the config, e.g. "ACEScg".
    std::vector<float> xyz_to_colorspace(const std::vector<float>& xyz, const std::string& colorspace) const;

    // The inverse: a colour space of the config to scene-linear XYZ.
    std::vector<float> colorspace_to_xyz(const std::vector<float>& rgb, const std::string& colorspace) const;

    // Scene-linear XYZ to display-encoded values in [0, 1] through display, view and look.
    std::vector<float> xyz_to_display(const std::vector<float>& xyz, const DisplayChoice& choice) const;
    // The same before the clip to [0, 1] (non-finite values kept): what a view leaves out of range.
    std::vector<float> xyz_to_display_unclipped(const std::vector<float>& xyz, const DisplayChoice& choice) const;

    // Display-encoded values (3 per pixel, in [0, 1]) of the choice's display colour space back to
    // display-referred CIE XYZ (D65, white Y = 1 for an SDR display): what an ICC profile of the
    // display describes. Nothing (and *why_not says why) where the view's colour space is not
    // display-referred or cannot be inverted.
    std::optional<std::vector<float>> display_encoding_to_xyz(const std::vector<float>& encoded, const DisplayChoice& choice,
                                                              std::string* why_not = nullptr) const;

    // The choice with defaults filled in; throws InputError naming what exists if a name is unknown.
    DisplayChoice resolve(const DisplayChoice& choice) const;

    // The text of spectrace's own config.
    static const char* embedded_config_text();

private:
    std::vector<float> xyz_to_aces(const std::vector<float>& xyz) const;
    void apply(OCIO_NAMESPACE::ConstProcessorRcPtr processor, std::vector<float>& rgb) const;
    mutable OCIO_NAMESPACE::ConstConfigRcPtr config_;  // gains the embedded config's LUTs as views use them
    bool embedded_ = false;
    std::string origin_;
    std::string interchange_;  // the colour space of the aces_interchange role
};

}  // namespace spectrace
