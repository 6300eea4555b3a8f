#pragma once
// The synthetic scene as a live frame source, paced at its frame rate; optionally it stops
// delivering between two times (a camera unplugged or hung), so the daemon's loss handling
// can be tested end to end.
#include <cstdint>
#include <optional>
#include <string>

#include "camera/frame_pacer.h"
#include "camera/frame_source.h"
#include "camera/synthetic_scene.h"

namespace hatchlight::camera {

struct FrameGap {
  double from_s = 0.0;  // seconds after the source was opened
  double to_s = 0.0;
};

class SyntheticSource : public FrameSource {
 public:
  SyntheticSource(SyntheticSceneConfig config, std::optional<FrameGap> gap, std::int64_t now_ns);
  int fd() const override { return pacer_.fd(); }
  FrameRead read() override;
  const std::string& description() const override { return description_; }

 private:
  SyntheticScene scene_;
  std::optional<FrameGap> gap_;
  FramePacer pacer_;
  std::int64_t start_ns_;
  std::int64_t next_index_ = 0;
  std::string description_ = "synthetic";
};

}  // namespace hatchlight::camera
