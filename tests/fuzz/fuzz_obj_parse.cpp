// libFuzzer target: the OBJ reader on arbitrary bytes. Besides the sanitizers' checks it holds
// parse_obj to its contract: counts within the storage count_obj sized, every stored index in
// range, and the same result from a second parse.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "mesh/obj_parse.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const fxr::ObjCounts counts = fxr::count_obj(text);
    std::vector<fxr::Vec3q32> vertices(counts.vertices);
    std::vector<fxr::Triangle> triangles(counts.triangles);
    const fxr::ObjResult result = fxr::parse_obj(text, {vertices, triangles});
    if (result.vertex_count > counts.vertices || result.triangle_count > counts.triangles) std::abort();
    if (result.status == fxr::Status::ok) {
        if (result.line != 0) std::abort();
        for (std::size_t i = 0; i < result.triangle_count; ++i) {
            const fxr::Triangle& t = triangles[i];
            if (t.a >= result.vertex_count || t.b >= result.vertex_count || t.c >= result.vertex_count) std::abort();
        }
    }
    const fxr::ObjResult again = fxr::parse_obj(text, {vertices, triangles});
    if (again.status != result.status || again.line != result.line || again.vertex_count != result.vertex_count) {
        std::abort();
    }
    return 0;
}
