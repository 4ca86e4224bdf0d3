#include "bench_body.hpp"

#include "file_io.hpp"
#include "uv_sphere.hpp"

namespace fxr::bench {

host::Result<> load_bench_body(std::string_view name, const std::string& models_dir, BenchBody& body) {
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
        host::Result<std::string> file = host::read_file(source);
        if (!file) return host::fail(std::move(file).error());
        text = std::move(file).value();
    }
    // The reference scene culls every back face (open parts too), as the renderers compared with do.
    const BodyOptions one_sided{.open = OpenParts::one_sided};
    if (auto r = body.core.load(text, source, one_sided); !r) return r;
    if (auto r = host::load_reference_body(text, source, body.reference, one_sided); !r) return r;
    body.twin = make_float_body(body.reference);
    return {};
}

}  // namespace fxr::bench
