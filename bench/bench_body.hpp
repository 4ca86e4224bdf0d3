// The bodies of the bench and of the instruction counts, each in the three forms its renderers
// take: the core's, the GLM reference's and the float twin's.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "float_body.hpp"
#include "loaded_body.hpp"
#include "reference.hpp"
#include "result.hpp"

namespace fxr::bench {

// The shipped bodies of the issue, by path under tests/data/models without ".obj".
inline constexpr std::array<std::string_view, 6> kBenchModels{"fer/kocka", "fer/teddy", "real/bunny",
                                                              "real/cow",  "fer/frog",  "fer/dragon"};

struct FrameSize {
    int width, height;
};
inline constexpr std::array<FrameSize, 2> kBenchSizes{{{240, 240}, {320, 240}}};

struct BenchBody {
    std::string name;
    host::LoadedBody core;
    host::ReferenceBody reference;
    FloatBodyStorage twin;
    std::size_t vertices() const { return core.vertex_count(); }
    std::size_t triangles() const { return core.body().triangles.size(); }
};

// `name` is a model under `models_dir` ("fer/kocka" reads MODELS_DIR/fer/kocka.obj) or the name of
// one of kSlopeSpheres (uv_sphere.hpp), generated in memory. A failure's problem is "PATH:LINE:
// message", or "PATH: message" when the file cannot be read.
host::Result<> load_bench_body(std::string_view name, const std::string& models_dir, BenchBody& body);

}  // namespace fxr::bench
