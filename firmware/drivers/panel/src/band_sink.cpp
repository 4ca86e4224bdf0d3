#include <fxr_panel/band_sink.hpp>

namespace fxr::panel {

Status PanelBandSink::deliver(void* context, const Rgb565Target& band) {
    PanelBandSink& self = *static_cast<PanelBandSink*>(context);
    const RowRange rows = rows_held(band);  // the last band may hold fewer rows than the target
    const std::size_t pixels = static_cast<std::size_t>(band.width) * static_cast<std::size_t>(rows.end - rows.begin);
    const PanelStatus status =
        self.sender_.send_band(rows.begin, std::span<const std::uint16_t>(band.pixels).first(pixels));
    if (status == PanelStatus::ok) return Status::ok;
    if (self.status_ == PanelStatus::ok) self.status_ = status;
    return Status::sink_failed;
}

}  // namespace fxr::panel
