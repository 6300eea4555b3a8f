#include "inputd/update_coalescer.h"

#include <algorithm>

namespace hatchlight::inputd {

namespace {

// The older of two input times, where 0 means "no input" and never wins.
std::uint64_t oldest(std::uint64_t a, std::uint64_t b) {
  if (a == 0) return b;
  if (b == 0) return a;
  return std::min(a, b);
}

void add_key(std::vector<std::string>& keys, const std::string& key) {
  if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
}

}  // namespace

void UpdateCoalescer::changed(const control::Update& update, std::uint64_t t_ns) {
  if (update.empty()) return;
  for (const control::Assignment& assignment : update) add_key(keys_, assignment.key);
  t_ns_ = oldest(t_ns_, t_ns);
}

UpdateCoalescer::Set UpdateCoalescer::take(const control::Update& state, std::uint64_t seq) {
  Set set{.assignments = {}, .t_ns = t_ns_};
  for (const control::Assignment& assignment : state) {
    if (std::find(keys_.begin(), keys_.end(), assignment.key) != keys_.end()) {
      set.assignments.push_back(assignment);
    }
  }
  sent_.push_back({seq, std::move(keys_), t_ns_});
  keys_.clear();
  t_ns_ = 0;
  return set;
}

void UpdateCoalescer::answered(std::uint64_t seq, bool resend) {
  // Replies come in order: sets older than `seq` still listed were answered with seq 0 (a line
  // the renderer could not read) and will hear nothing more.
  while (!sent_.empty() && sent_.front().seq <= seq) {
    if (resend && sent_.front().seq == seq) {
      for (const std::string& key : sent_.front().keys) add_key(keys_, key);
      t_ns_ = oldest(t_ns_, sent_.front().t_ns);
    }
    sent_.pop_front();
  }
}

void UpdateCoalescer::clear() {
  keys_.clear();
  t_ns_ = 0;
  sent_.clear();
}

}  // namespace hatchlight::inputd
