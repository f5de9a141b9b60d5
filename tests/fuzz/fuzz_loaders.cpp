// libFuzzer target for the scene loader and the OBJ reader. Each input is tried both ways: as a
// scene file, and as an OBJ file that a fixed scene names. Either may load or be refused; a
// refusal must be an InputError that names the file and a JSON pointer. Anything else, a crash,
// a sanitizer report or a hang, is a bug.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

#include "io/scene_images.h"
#include "scene/scene_loader.h"
#include "util/errors.h"

namespace spectrace {

// The loader's JSON is fuzzed without OpenImageIO and OpenColorIO (host/io/scene_images.h): an
// environment map or a texture named by a fuzzed scene is refused as an unreadable image.
void read_environment_image(const JsonReader& image, const std::optional<JsonReader>&, const std::string&, EnvironmentMap& map) {
    image.fail("an image file OpenImageIO can read; \"" + map.file + "\": not read by the fuzzer");
}
void read_texture_image(const JsonReader& image, const std::optional<JsonReader>&, const std::string&, TextureImage& t) {
    image.fail("an image file OpenImageIO can read; \"" + t.file + "\": not read by the fuzzer");
}

}  // namespace spectrace

namespace {

void expect_named(const spectrace::InputError& e, const std::string& prefix) {
    if (std::string(e.what()).rfind(prefix, 0) != 0) {
        std::fprintf(stderr, "refusal without its file and pointer: %s\n", e.what());
        std::abort();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        (void)spectrace::parse_scene(text, "fuzz.json");
    } catch (const spectrace::InputError& e) {
        expect_named(e, "fuzz.json: /");
    }
    // In the working folder (the build's, under ctest), one file per process.
    static const std::string obj = "spectrace-fuzz-" + std::to_string(getpid()) + ".obj";
    std::ofstream(obj, std::ios::binary) << text;
    try {
        (void)spectrace::parse_scene(R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]},
            "materials": {"m": {"type": "lambert"}},
            "shapes": [{"type": "mesh", "file": ")" + obj + R"(", "material": "m"}]})",
                                     "mesh.json");
    } catch (const spectrace::InputError& e) {
        expect_named(e, "mesh.json: /shapes/0");
    }
    return 0;
}
