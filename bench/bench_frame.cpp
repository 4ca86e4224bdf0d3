#include "bench_frame.hpp"

#include <algorithm>

namespace fxr::bench {

host::RenderOptions bench_options(ShadeMode mode, FrameSize size) {
    host::RenderOptions options;
    options.apply_bench_preset();
    options.scene.mode = mode;
    options.width = size.width;
    options.height = size.height;
    return options;
}

BenchFrame::BenchFrame(const BenchBody& body, const host::RenderOptions& options)
    : body_(body),
      options_(options),
      palette_(make_palette(options.color)),
      background_(pack_rgb565(options.background)),
      colour_(static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height)),
      depth_(colour_.size()),
      core_screen_(body.vertices()),
      core_intensity_(body.vertices()),
      core_drawn_faces_(drawn_face_words(body.core.body().triangles.size())),
      twin_screen_(body.vertices()),
      twin_intensity_(body.vertices()),
      core_target_{colour_, {depth_}, options.width, options.height, &palette_},
      twin_target_{colour_, depth_, options.width, options.height, &palette_} {}

void BenchFrame::clear() {
    std::fill(colour_.begin(), colour_.end(), background_);
    std::fill(depth_.begin(), depth_.end(), kDepthFar);
}

Status BenchFrame::render_core(RenderStats& stats) {
    return render(body_.core.body(), options_.scene, {core_screen_, core_intensity_, core_drawn_faces_}, core_target_,
                  stats);
}

Status BenchFrame::render_twin(RenderStats& stats) {
    return render_float(body_.twin.view(), options_.scene, {twin_screen_, twin_intensity_}, twin_target_, stats);
}

Status BenchFrame::render_glm(host::ReferenceFrame& frame) const {
    return host::render_reference(body_.reference, options_, frame);
}

std::size_t BenchFrame::covered_pixels() const {
    std::size_t covered = 0;
    const bool wire = options_.scene.mode == ShadeMode::wire;
    for (std::size_t i = 0; i < colour_.size(); ++i) {
        covered += (wire ? colour_[i] != background_ : depth_[i] != kDepthFar) ? 1u : 0u;
    }
    return covered;
}

}  // namespace fxr::bench
