// What a display-referred file tells viewers about its colour: the display's primaries, white and
// transfer function as an ICC profile (built with Little CMS), or PNG's sRGB chunk for sRGB, so
// that browsers and viewers show the values as the display they were made for would.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace spectrace {

struct DisplayProfile {
    std::string description;          // the profile's description tag, e.g. "Display P3 (spectrace)"
    bool is_srgb = false;             // PNG: write the sRGB chunk instead of an ICC profile
    std::vector<unsigned char> icc;   // the ICC profile (v4) bytes
};

// The profile of an OpenColorIO display, recognised by name: spectrace's own displays ("sRGB -
// Display", "Display P3 - Display", "Rec.1886 Rec.709 - Display") and displays of other configs
// whose name says sRGB, P3 or Rec.1886/BT.1886. Nothing for a display it does not know.
std::optional<DisplayProfile> display_profile(const std::string& display);

// The description tag of an ICC profile held in memory ("" if it cannot be read).
std::string icc_description(const std::vector<unsigned char>& icc);

}  // namespace spectrace
