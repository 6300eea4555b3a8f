#include "inputd/live_input_group.h"

#include <algorithm>

namespace hatchlight::inputd {

LiveInputGroup::LiveInputGroup(std::vector<std::unique_ptr<LiveInputs>> members)
    : members_(std::move(members)), fd_counts_(members_.size(), 0) {}

void LiveInputGroup::append_poll_fds(std::vector<pollfd>& fds) const {
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const std::size_t before = fds.size();
    members_[i]->append_poll_fds(fds);
    fd_counts_[i] = fds.size() - before;
  }
}

std::vector<mapping::TimedInput> LiveInputGroup::service(std::span<const pollfd> ready,
                                                         std::int64_t now_ns) {
  std::vector<mapping::TimedInput> out;
  std::size_t offset = 0;
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const std::size_t begin = std::min(offset, ready.size());
    const std::size_t count = std::min(fd_counts_[i], ready.size() - begin);
    for (mapping::TimedInput& input : members_[i]->service(ready.subspan(begin, count), now_ns)) {
      out.push_back(std::move(input));
    }
    offset += fd_counts_[i];
  }
  return out;
}

std::optional<std::int64_t> LiveInputGroup::next_deadline_ns() const {
  std::optional<std::int64_t> next;
  for (const auto& member : members_) {
    const std::optional<std::int64_t> t = member->next_deadline_ns();
    if (t && (!next || *t < *next)) next = t;
  }
  return next;
}

std::vector<control::DevicePresence> LiveInputGroup::devices() const {
  std::vector<control::DevicePresence> all;
  for (const auto& member : members_) {
    for (control::DevicePresence& device : member->devices()) all.push_back(std::move(device));
  }
  return all;
}

void LiveInputGroup::set_quiet(bool quiet, std::int64_t now_ns) {
  for (const auto& member : members_) member->set_quiet(quiet, now_ns);
}

}  // namespace hatchlight::inputd
