// Split renders: shards of disjoint sample ranges, merged, give the image of one render of all the
// samples. Every sample is a pure function of (seed, pixel, sample index, branch, dimension) and
// light-tracer splats add in fixed point, so a shard's float sums over its range are the same
// floats a single render accumulates over that range; a single render that folds its float sums
// into double at the shard boundaries (RenderControls::fold_samples_per_half) adds them in the
// same order as the merge. So the merge is bit-identical to it.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "app/film_file.h"
#include "render/film_sums.h"
#include "render/progressive_sequence.h"
#include "shared/layout.h"
#include "test_support.h"
#include "util/errors.h"

using namespace spectrace;
namespace fs = std::filesystem;

namespace {

constexpr int kShards = 4, kShardSamples = 8;

RenderResult single(const Scene& s) {
    RenderControls c;
    c.spp = kShards * kShardSamples;
    c.fold_samples_per_half = kShardSamples / 2;  // a fold at every shard boundary
    c.adaptive = false;
    return render(support::device(), s, c);
}

RenderResult merged(const Scene& s) {
    FilmSums total;
    RenderResult out;
    for (int k = 0; k < kShards; ++k) {
        RenderControls c;
        const auto range = shard_range(k, kShards, kShards * kShardSamples);
        c.spp = static_cast<int>(range[1]);
        c.first_sample = range[0];
        c.keep_sums = true;
        RenderResult r = render(support::device(), s, c);
        EXPECT_TRUE(r.sums);
        if (k == 0) total = *r.sums;
        else add_sums(total, *r.sums);
        out.bins = r.bins;
        out.width = r.width;
        out.height = r.height;
    }
    resolve_sums(out.bins, total, out.spectral, out.lines, out.xyz);
    return out;
}

}  // namespace

TEST(Distributed, FourShardsMergeBitIdenticalToOneRenderForPathLightAndHybrid) {
    for (const auto& [name, integrator] : {std::pair{"cornell-spectral", Integrator::Path},
                                           std::pair{"laser-prism", Integrator::Light},
                                           std::pair{"caustic", Integrator::Hybrid}}) {
        Scene s = support::shipped_scene(name, 40, 24, 1);
        s.render.integrator = integrator;
        const RenderResult a = single(s), b = merged(s);
        EXPECT_GT(support::image_mean_luminance(a.xyz), 0.0) << name;
        EXPECT_EQ(a.xyz, b.xyz) << name;  // every float
        EXPECT_EQ(a.spectral, b.spectral) << name;
        EXPECT_EQ(a.lines, b.lines) << name;
    }
}

TEST(Distributed, ShardRangesAreDisjointAndCoverTheSamples) {
    for (int n : {1, 3, 4, 7, 64})
        for (std::uint32_t samples : {1u, 16u, 100u, 4096u}) {
            std::uint32_t next = 0;
            for (int k = 0; k < n; ++k) {
                const auto r = shard_range(k, n, samples);
                EXPECT_EQ(r[0], next) << k << "/" << n << " of " << samples;
                next = r[0] + r[1];
            }
            EXPECT_EQ(next, samples);
        }
    // samples_in_batch counts the batches of any range.
    for (std::uint32_t first : {0u, 3u, 8u, 13u})
        for (int n : {0, 1, 7, 8, 9, 100}) {
            int total = 0;
            for (int b = 0; b < ST_BATCHES; ++b) {
                int expect = 0;
                for (std::uint32_t s = first; s < first + static_cast<std::uint32_t>(n); ++s) expect += static_cast<int>(s % ST_BATCHES) == b;
                EXPECT_EQ(samples_in_batch(first, n, b), expect) << first << " " << n << " " << b;
                total += samples_in_batch(first, n, b);
            }
            EXPECT_EQ(total, n);
        }
}

TEST(Distributed, MergeCommandRefusesPartsThatDoNotBelongAndWritesNothing) {
    const std::string dir = support::temp_folder("distributed_cli");
    const std::string scene = SPECTRACE_SOURCE_DIR "/scenes/phong-spheres.json";
    const std::string small = " --width 24 --height 16 --spp 8 --quiet";
    auto shard = [&](const std::string& scene_path, const std::string& k, const std::string& out, const std::string& extra = "") {
        const auto r = support::run_spectrace("render '" + scene_path + "' --shard " + k + " -o '" + dir + "/" + out + "'" + small + extra);
        EXPECT_EQ(r.exit_code, 0) << r.output;
    };
    shard(scene, "0/2", "a.film");
    shard(scene, "1/2", "b.film");
    shard(SPECTRACE_SOURCE_DIR "/scenes/lambert-d65.json", "1/2", "other.film");
    shard(scene, "1/2", "seed.film", " --seed 9");
    shard(SPECTRACE_SOURCE_DIR "/scenes/lambert-d65.json", "1/2", "other7.film", " --seed 7");  // phong-spheres' seed
    // The good merge, a tree merge (a film of a film) and its image.
    auto merge = [&](const std::string& parts, const std::string& out) {
        return support::run_spectrace("merge " + parts + " -o '" + dir + "/" + out + "'");
    };
    auto in = [&](const std::string& f) { return "'" + dir + "/" + f + "'"; };
    ASSERT_EQ(merge(in("a.film") + " " + in("b.film"), "ab.exr").exit_code, 0);
    ASSERT_EQ(merge(in("a.film"), "a2.film").exit_code, 0);
    const auto tree = merge(in("a2.film") + " " + in("b.film"), "tree.exr");
    ASSERT_EQ(tree.exit_code, 0) << tree.output;
    const auto same = support::run_spectrace("compare " + in("tree.exr") + " " + in("ab.exr"));
    EXPECT_NE(same.output.find("max           0\n"), std::string::npos) << same.output;
    // What does not belong: exit 2, naming the file and the field, and no output.
    struct Bad {
        std::string parts, says;
    };
    std::ofstream(dir + "/truncated.film", std::ios::binary)
        << std::ifstream(dir + "/b.film", std::ios::binary).rdbuf();
    fs::resize_file(dir + "/truncated.film", fs::file_size(dir + "/truncated.film") - 100);
    {  // a whole film of another version (an edited one is damage: its checksum fails)
        FilmFile other = read_film(dir + "/b.film");
        other.header.version = "9.9.9";
        write_film(dir + "/version.film", other);
    }
    {  // a film of the format before two batches: its first line says so
        std::ifstream f(dir + "/b.film", std::ios::binary);
        std::string t((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
        t.replace(0, std::strlen("spectrace film 3"), "spectrace film 2");
        std::ofstream(dir + "/format2.film", std::ios::binary) << t;
    }
    std::ofstream(dir + "/edited.film", std::ios::binary) << [&] {
        std::ifstream f(dir + "/b.film", std::ios::binary);
        std::string t((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
        const auto at = t.find("\"version\":\"" SPECTRACE_VERSION "\"");
        t.replace(at, std::strlen("\"version\":\"" SPECTRACE_VERSION "\""), "\"version\":\"9.9.9\"");
        return t;
    }();
    for (const Bad& b : {Bad{in("a.film") + " " + in("other.film"), "other.film: the seed is 1, but the films before it have 7: it does not belong"},
                         Bad{in("a.film") + " " + in("other7.film"), "digest of the scene and options"},
                         Bad{in("a.film") + " " + in("seed.film"), "the seed is 9"},
                         Bad{in("a.film") + " " + in("a.film"), "overlap"},
                         Bad{in("a.film") + " " + in("truncated.film"), "truncated"},
                         Bad{in("a.film") + " " + in("version.film"), "spectrace version is 9.9.9"},
                         Bad{in("a.film") + " " + in("edited.film"), "do not match their checksum"},
                         Bad{in("a.film") + " " + in("format2.film"), "format 2, with 8 batches where there are now 2"}}) {
        const auto r = merge(b.parts, "bad.exr");
        EXPECT_EQ(r.exit_code, 2) << b.parts << "\n" << r.output;
        EXPECT_NE(r.output.find(b.says), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(dir + "/bad.exr"));
    }
    // A shard writes a film, and says so before rendering.
    const auto png = support::run_spectrace("render '" + scene + "' --shard 0/2 -o '" + dir + "/x.png'" + small);
    EXPECT_EQ(png.exit_code, 2) << png.output;
    const auto k = support::run_spectrace("render '" + scene + "' --shard 2/2 -o '" + dir + "/x.film'" + small);
    EXPECT_EQ(k.exit_code, 2) << k.output;
}
