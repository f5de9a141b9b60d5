// `spectrace compare A B`: how far image A is from image B (the reference).
#pragma once

#include <string>
#include <vector>

#include "color/color_pipeline.h"

namespace spectrace {

struct ImageDifference {
    int width = 0, height = 0;
    std::string space;        // where RMSE, relMSE and the maximum are measured
    double rmse = 0;          // sqrt(mean over pixels and channels of (a - b)^2)
    double relmse = 0;        // mean of (a - b)^2 / (b^2 + (0.1 mean_channel(b))^2)
    double error = -1;        // the render's error figure, measured (render/error_estimate.h): scene-linear, no mask
    double error_p95 = -1;
    double max_abs = 0;       // largest |a - b|
    double mean_delta_e = 0;  // mean CIEDE2000 of the two as the sRGB display shows them
    std::size_t pixels = 0;   // compared: all, or those of the mask
};

// Both images must have the same size and at least 3 channels (the first three are compared).
// Scene-linear EXRs are compared in CIE XYZ (each from its own colour space, spectrace:colorSpace or
// oiio:ColorSpace, else ACEScg); when either is a display image (PNG, JPEG, TIFF), both are
// compared as display-encoded sRGB. With a mask (an image of the same size), only the pixels
// whose first channel is above 0 count. Throws InputError for an unreadable or mismatched file.
ImageDifference compare_images(const std::string& a, const std::string& b, const ColorPipeline& color,
                               const std::string& mask = "");

// A scene-linear EXR's pixels in CIE XYZ (from the colour space in its header), 3 floats per
// pixel; throws InputError for a display image or an unreadable file.
std::vector<float> read_xyz_image(const std::string& path, const ColorPipeline& color, int& width, int& height);

// Prints the difference (a table, or JSON with `json`); exit 0, or 2 for bad input.
int run_compare(const std::string& a, const std::string& b, bool json, const std::string& ocio_config,
                const std::string& mask = "");

}  // namespace spectrace
