#pragma once
// A /dev/hidrawN node opened directly, for the daemon's poll() loop: hidapi 0.13 hands out no
// file descriptor to poll, so the live path reads the node itself (one report per read()).
// Ids, name and report descriptor come from the hidraw ioctls. Device code: thin on purpose.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "control/util/unique_fd.h"

namespace hatchlight::hid {

struct HidrawInfo {
  std::string path;
  std::string name;
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
  std::vector<std::uint8_t> report_descriptor;
};

struct HidrawNothing {};  // no report pending
struct HidrawGone {};     // unplugged (or any read error)
using HidrawRead = std::variant<HidrawNothing, std::vector<std::uint8_t>, HidrawGone>;

class HidrawNode {
 public:
  // Throws std::runtime_error naming the node and the reason (permission, not a hidraw node).
  explicit HidrawNode(const std::string& path);
  // A node opened elsewhere (a descriptor handed over), described by `info`. Any non-blocking
  // fd that delivers one report per read() works: tests replay recorded reports through a
  // SOCK_SEQPACKET socket and unplug the "device" by closing its other end.
  HidrawNode(control::UniqueFd fd, HidrawInfo info);

  const HidrawInfo& info() const { return info_; }
  int fd() const { return fd_.get(); }
  HidrawRead read();

 private:
  control::UniqueFd fd_;
  HidrawInfo info_;
};

}  // namespace hatchlight::hid
