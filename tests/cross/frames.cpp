// The frames whose bits must be the same on every CPU, one line each, for tests/cross to compare:
//   NAME fnv1a64 HASH drawn N     each golden case of CASES_FILE (tests/golden/cases.txt)
//   random K fnv1a64 HASH drawn N RANDOM random scenes (random_scenes.hpp: every mode, culling,
//                                 lighting and size) of shipped and generated bodies
// Each frame is also rendered in bands (16 and 7 rows, and a random height for the random ones),
// which must give the same pixels: a mismatch is a line "NAME bands differ" and exit status 1.
// The core and the platform library only: it is built for Arm Linux and run under qemu-user.
//   fxr_frames MODELS_DIR CASES_FILE RANDOM
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "frame_hash.hpp"
#include "golden_cases.hpp"
#include "options.hpp"
#include "random_scenes.hpp"

namespace {

using namespace fxr;

bool report(const std::string& name, const host::LoadedBody& body, const host::SceneOptions& options,
            std::initializer_list<int> band_heights) {
    test::CaseFrame whole;
    if (auto r = test::render_frame_of(body, options, 0, whole); !r) {
        std::printf("%s %s\n", name.c_str(), r.error().c_str());
        return true;  // a status the same on every CPU (a camera the core refuses)
    }
    std::printf("%s fnv1a64 %s drawn %u\n", name.c_str(), test::hex64(frame_hash(whole.pixels)).c_str(),
                whole.stats.drawn);
    bool same = true;
    for (const int rows : band_heights) {
        test::CaseFrame banded;
        if (!test::render_frame_of(body, options, rows, banded) || banded.pixels != whole.pixels) {
            std::printf("%s bands differ (%d rows)\n", name.c_str(), rows);
            same = false;
        }
    }
    return same;
}

}  // namespace

int main(int argc, char** argv) {
    const auto random_count = argc == 4 ? host::parse_count(argv[3]) : std::nullopt;
    if (!random_count) return std::fprintf(stderr, "usage: fxr_frames MODELS_DIR CASES_FILE RANDOM\n"), 2;
    const std::string models = argv[1];
    std::vector<test::GoldenCase> cases;
    if (auto r = test::read_golden_cases(argv[2], cases); !r) return std::fprintf(stderr, "%s\n", r.error().c_str()), 1;
    bool ok = true;
    for (const test::GoldenCase& c : cases) {
        host::SceneOptions options;
        host::LoadedBody body;
        if (auto r = test::load_case(c, models, options, body); !r) {
            return std::fprintf(stderr, "%s: cannot prepare the case %s\n", r.error().c_str(), c.name.c_str()), 1;
        }
        ok = report(c.name, body, options, {16, 7}) && ok;
    }

    std::vector<host::LoadedBody> bodies;
    for (const char* name :
         {"fer/kocka.obj", "real/icosahedron.obj", "fer/teddy.obj", "real/bunny.obj", "real/spider.obj",
          "textured/numbered_cube.obj", "textured/uv_sphere.obj", "textured/three_materials.obj"}) {
        bodies.emplace_back();
        const std::string path = models + "/" + name;
        const host::Result<std::string> text = host::read_file(path);
        const host::Result<> loaded = text ? bodies.back().load(*text, path) : host::fail(text.error());
        if (!loaded) return std::fprintf(stderr, "%s\n", loaded.error().c_str()), 1;
    }
    {  // the sphere's texture sampled bilinearly and clamped
        const std::string path = models + "/textured/uv_sphere.obj";
        bodies.emplace_back();
        const host::Result<std::string> text = host::read_file(path);
        const host::Result<> loaded =
            text ? bodies.back().load(
                       *text, path, {},
                       {.sampling = Sampling::bilinear, .wrap = Wrap::clamp, .texture = {}, .decode = true})
                 : host::fail(text.error());
        if (!loaded) return std::fprintf(stderr, "%s\n", loaded.error().c_str()), 1;
    }
    std::mt19937_64 random(0x5eedc0de);
    while (bodies.size() < 25) {  // generated soups; one whose points coincide is refused and replaced
        host::LoadedBody body;
        if (body.load(host::generated_body(random), "generated")) bodies.push_back(std::move(body));
    }
    for (int k = 0; k < *random_count; ++k) {
        host::SceneOptions options;
        host::random_scene(random, options);
        const std::size_t b = static_cast<std::size_t>(random() % bodies.size());
        const int rows = 1 + static_cast<int>(random() % static_cast<std::uint64_t>(options.height));
        ok = report("random " + std::to_string(k), bodies[b], options, {rows}) && ok;
    }
    return ok ? 0 : 1;
}
