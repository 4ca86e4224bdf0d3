// The storage a FrameSender needs for changed windows (fxr_panel/frame_sender.hpp), on the heap:
// the panel's copy of the frame and the planner's scratch, sized for `geometry`.
#pragma once

#include <cstdint>
#include <vector>

#include <fxr_panel/frame_sender.hpp>

namespace fxr::panel {

class SenderBuffers {
public:
    explicit SenderBuffers(const Geometry& geometry)
        : shown_(static_cast<std::size_t>(geometry.width) * static_cast<std::size_t>(geometry.height)),
          growing_(changed_span_entries(geometry.width)),
          still_growing_(growing_.size()),
          runs_(growing_.size()) {}

    SenderStorage storage() { return {shown_, {growing_, still_growing_, runs_}}; }

private:
    std::vector<std::uint16_t> shown_;
    std::vector<Window> growing_, still_growing_;
    std::vector<SpanRun> runs_;
};

}  // namespace fxr::panel
