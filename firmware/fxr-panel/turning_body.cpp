#include "turning_body.hpp"

#include <fxr/target.hpp>

namespace fxr::panel {

TurningBody::TurningBody(const host::LoadedBody& body, const host::SceneOptions& scene, int width, int height,
                         std::int32_t turn_deg_q16)
    : body_(body),
      scene_(scene.scene),
      width_(width),
      height_(height),
      turn_deg_q16_(turn_deg_q16),
      palette_(make_palette(scene.color)),
      background_(pack_rgb565(scene.background)),
      pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height)),
      depth_(pixels_.size()),
      intensities_(intensity_entries(body.body(), scene.scene)),
      screen_(body.vertex_count()),
      drawn_faces_(drawn_face_words(body.body().triangles.size())) {}

Scene TurningBody::scene_at(std::uint64_t frame_index) const {
    // The angle k * step reduced modulo 360 degrees (Q16.16) before it could overflow.
    constexpr std::int64_t kFullTurnQ16 = std::int64_t{360} << 16;
    const std::int64_t angle = static_cast<std::int64_t>(frame_index % static_cast<std::uint64_t>(kFullTurnQ16)) *
                               turn_deg_q16_ % kFullTurnQ16;
    return turned_body(scene_, Q16{static_cast<std::int32_t>(angle)});  // the lights stay
}

host::Result<> TurningBody::render(std::uint64_t frame_index) {
    const Scene scene = scene_at(frame_index);
    Rgb565Target target{pixels_, depth_, width_, height_, &palette_, kEveryRow, background_};
    target.clear();
    RenderStats stats{};
    const Status status = fxr::render(body_.body(), scene, {screen_, intensities_, drawn_faces_}, target, stats);
    if (status != Status::ok)
        return host::fail(std::string("cannot render frame ") + std::to_string(frame_index) + ": " +
                          status_text(status));
    return {};
}

}  // namespace fxr::panel
