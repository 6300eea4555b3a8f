#include "camera/synthetic_source.h"

#include "control/util/monotonic_clock.h"

namespace hatchlight::camera {

SyntheticSource::SyntheticSource(SyntheticSceneConfig config, std::optional<FrameGap> gap,
                                 std::int64_t now_ns)
    : scene_(config), gap_(gap), pacer_(config.frames_per_s), start_ns_(now_ns) {}

FrameRead SyntheticSource::read() {
  const std::uint64_t ticks = pacer_.take_ticks();
  if (ticks == 0) return {};
  const auto now_ns = static_cast<std::int64_t>(control::monotonic_ns());
  const double since_s = static_cast<double>(now_ns - start_ns_) / 1e9;
  // Frames a slow reader missed are skipped, as a camera drops them: the next is the newest.
  next_index_ += static_cast<std::int64_t>(ticks);
  if (gap_ && since_s >= gap_->from_s && since_s < gap_->to_s) return {};
  FrameRead read;
  read.status = FrameRead::Status::Frame;
  read.frame.bgr = scene_.render(next_index_ - 1).bgr;
  read.frame.t_ns = now_ns;
  return read;
}

}  // namespace hatchlight::camera
