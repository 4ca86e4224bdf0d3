// The core's strip rendering straight to the panel: a BandSink for fxr::render_bands (or
// render_scene_bands) that gives each finished band to a FrameSender, so only a band of the frame
// is ever in RAM. For example, per frame:
//
//   fxr::panel::PanelBandSink to_panel(sender);
//   if (sender.begin_frame() != PanelStatus::ok) ...
//   fxr::Status rendered = fxr::render_bands(body, scene, scratch, band, layout, to_panel.sink(), stats);
//   // rendered == fxr::Status::sink_failed: to_panel.status() says why
//   if (sender.end_frame(sent) != PanelStatus::ok) ...
#pragma once

#include <fxr/render.hpp>
#include <fxr/target.hpp>

#include <fxr_panel/frame_sender.hpp>
#include <fxr_panel/status.hpp>

namespace fxr::panel {

class PanelBandSink {
public:
    explicit PanelBandSink(FrameSender& sender) : sender_(sender) {}

    // The sink to pass to render_bands; valid while this object lives.
    BandSink<Rgb565Target> sink() { return {this, &PanelBandSink::deliver}; }
    // The first failure of send_band (ok while none): why render_bands returned sink_failed.
    PanelStatus status() const { return status_; }

private:
    static Status deliver(void* context, const Rgb565Target& band);

    FrameSender& sender_;
    PanelStatus status_ = PanelStatus::ok;
};

}  // namespace fxr::panel
