#include "bench_body.hpp"

#include "file_io.hpp"
#include "uv_sphere.hpp"

namespace fxr::bench {

bool load_bench_body(std::string_view name, const std::string& models_dir, BenchBody& body, std::string& error) {
    body.name = std::string(name);
    std::string text;
    std::string source;
    for (const SphereSpec& sphere : kSlopeSpheres) {
        if (sphere.name == name) {
            text = uv_sphere_obj(sphere.rings, sphere.segments);
            source = body.name;
        }
    }
    if (source.empty()) {
        source = models_dir + "/" + body.name + ".obj";
        if (!host::read_file(source, text, error)) return false;
    }
    // The reference scene culls every back face (open parts too), as the renderers compared with do.
    const BodyOptions one_sided{.open = OpenParts::one_sided};
    if (!body.core.load(text, source, error, one_sided)) return false;
    if (!host::load_reference_body(text, source, body.reference, error, one_sided)) {
        return false;
    }
    body.twin = make_float_body(body.reference);
    return true;
}

}  // namespace fxr::bench
