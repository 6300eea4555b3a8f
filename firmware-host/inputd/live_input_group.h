#pragma once
// Several LiveInputs as one (the device set and the camera), so the daemon's loop still
// sees one object: fds concatenated in member order, each member served its own slice.
#include <memory>
#include <vector>

#include "inputd/live_inputs.h"

namespace hatchlight::inputd {

class LiveInputGroup : public LiveInputs {
 public:
  explicit LiveInputGroup(std::vector<std::unique_ptr<LiveInputs>> members);

  void append_poll_fds(std::vector<pollfd>& fds) const override;
  std::vector<mapping::TimedInput> service(std::span<const pollfd> ready,
                                           std::int64_t now_ns) override;
  std::optional<std::int64_t> next_deadline_ns() const override;
  std::vector<control::DevicePresence> devices() const override;
  void set_quiet(bool quiet, std::int64_t now_ns) override;

 private:
  std::vector<std::unique_ptr<LiveInputs>> members_;
  mutable std::vector<std::size_t> fd_counts_;  // per member, as of the last append_poll_fds
};

}  // namespace hatchlight::inputd
