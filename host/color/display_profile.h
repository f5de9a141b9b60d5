// What a display-referred file tells viewers about its colour: the display's primaries, white and
// transfer functions as an ICC profile (built with Little CMS), or PNG's sRGB chunk for sRGB, so
// that browsers and viewers show the values as the display they were made for would. The profile
// is fitted to the display's own transform (its encoded values back to display-referred XYZ, as
// the config defines it), never guessed from its name.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace spectrace {

struct DisplayProfile {
    std::string description;          // the profile's description tag, e.g. "sRGB - Display, spectrace"
    bool is_srgb = false;             // sRGB primaries, white and curve: PNG writes its sRGB chunk instead
    std::vector<unsigned char> icc;   // the ICC profile (v4) bytes
};

// The display-encoded RGB values (3 floats each, in [0, 1]) whose display-referred XYZ a profile
// is fitted to.
const std::vector<float>& display_profile_probes();

// The ICC profile of a display whose probes map to `xyz` (display-referred CIE XYZ, D65): a
// matrix of its primaries and white with a curve per channel (parametric where sRGB or a power
// fits, else tabulated). Nothing, and *why_not says why, where that model does not hold to
// within 1e-3 of white (the encoding mixes channels, as HLG's system gamma does) or the encoded
// white is not the reference white (an HDR encoding such as PQ, whose white is 10000 cd/m^2):
// no tag is better than a wrong one.
std::optional<DisplayProfile> fit_display_profile(const std::vector<float>& xyz, const std::string& description,
                                                  std::string* why_not);

// The sRGB decoding (IEC 61966-2-1): display-encoded v in [0, 1] to linear light.
double srgb_decode(double v);

// The description tag of an ICC profile held in memory ("" if it cannot be read).
std::string icc_description(const std::vector<unsigned char>& icc);

}  // namespace spectrace
