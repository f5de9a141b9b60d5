// The PNG sRGB chunk's rendering intent, set after OpenImageIO wrote the file.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "io/png_chunks.h"

using namespace spectrace;

namespace {

// A 2x2 sRGB PNG as OpenImageIO encodes it (with its sRGB chunk).
std::vector<unsigned char> oiio_srgb_png() {
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);
    auto out = OIIO::ImageOutput::create("a.png");
    if (!out) return bytes;
    out->set_ioproxy(&memory);
    OIIO::ImageSpec spec(2, 2, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    EXPECT_TRUE(out->open("a.png", spec));
    const float pixels[12] = {0, 0.25f, 0.5f, 1, 1, 1, 0, 0, 0, 0.75f, 0.5f, 0.25f};
    EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels));
    EXPECT_TRUE(out->close());
    return bytes;
}

// What OpenImageIO reads back from `bytes` (through a file): its colour space.
std::string colour_space_read_back(const std::vector<unsigned char>& bytes) {
    const std::string path = testing::TempDir() + "spectrace_png_chunks.png";
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    auto in = OIIO::ImageInput::open(path);
    if (!in) return "unreadable";
    return in->spec().get_string_attribute("oiio:ColorSpace");
}

}  // namespace

TEST(PngChunks, TheSrgbIntentIsSetWithAValidCrc) {
    const std::vector<unsigned char> original = oiio_srgb_png();
    ASSERT_EQ(png_srgb_intent(original), static_cast<int>(PngIntent::Absolute)) << "OpenImageIO 2.4 writes absolute";
    // Setting the intent it has reproduces libpng's bytes, CRC included (a wrong CRC is not
    // noticed by readers that only warn).
    std::vector<unsigned char> same = original;
    ASSERT_TRUE(set_png_srgb_intent(same, PngIntent::Absolute));
    EXPECT_EQ(same, original);
    std::vector<unsigned char> perceptual = original;
    ASSERT_TRUE(set_png_srgb_intent(perceptual, PngIntent::Perceptual));
    EXPECT_EQ(png_srgb_intent(perceptual), 0);
    EXPECT_EQ(perceptual.size(), original.size());
    EXPECT_EQ(colour_space_read_back(perceptual), "sRGB");
}

TEST(PngChunks, FilesWithoutAnSrgbChunkAreLeftAlone) {
    std::vector<unsigned char> not_png = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13};
    EXPECT_FALSE(set_png_srgb_intent(not_png, PngIntent::Perceptual));
    EXPECT_EQ(png_srgb_intent(not_png), -1);
    std::vector<unsigned char> truncated = oiio_srgb_png();
    truncated.resize(20);
    EXPECT_FALSE(set_png_srgb_intent(truncated, PngIntent::Perceptual));
}
