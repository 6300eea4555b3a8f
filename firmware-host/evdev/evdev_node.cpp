#include "evdev/evdev_node.h"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace hatchlight::evdev {

namespace {

constexpr std::size_t kEventsPerRead = 64;

std::runtime_error node_error(const std::string& path, const std::string& what) {
  return std::runtime_error("evdev: " + path + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

EvdevEvent to_evdev_event(const input_event& event) {
  return {static_cast<std::int64_t>(event.input_event_sec) * 1'000'000'000 +
              static_cast<std::int64_t>(event.input_event_usec) * 1'000,
          event.type, event.code, event.value};
}

EvdevNode::EvdevNode(const std::string& path)
    : fd_(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)) {
  if (!fd_.valid()) throw node_error(path, "cannot open");
  info_.path = path;
  input_id id{};
  if (ioctl(fd_.get(), EVIOCGID, &id) < 0) throw node_error(path, "not an evdev node");
  info_.vendor_id = id.vendor;
  info_.product_id = id.product;
  std::array<char, 256> name{};
  if (ioctl(fd_.get(), EVIOCGNAME(name.size() - 1), name.data()) >= 0) info_.name = name.data();
  int clock = CLOCK_MONOTONIC;
  if (ioctl(fd_.get(), EVIOCSCLOCKID, &clock) < 0)
    throw node_error(path, "cannot switch to CLOCK_MONOTONIC");
}

void EvdevNode::grab() {
  if (ioctl(fd_.get(), EVIOCGRAB, 1) < 0)
    throw node_error(info_.path, "cannot grab (another process holds it?)");
}

EvdevRead EvdevNode::read() {
  std::vector<EvdevEvent> events;
  std::array<input_event, kEventsPerRead> buffer{};
  for (;;) {
    const ssize_t length = ::read(fd_.get(), buffer.data(), sizeof buffer);
    if (length < 0 && errno == EINTR) continue;
    if (length < 0 && errno == EAGAIN) return events;
    if (length <= 0) return EvdevGone{};  // ENODEV after an unplug
    const auto count = static_cast<std::size_t>(length) / sizeof(input_event);
    for (std::size_t i = 0; i < count; ++i) events.push_back(to_evdev_event(buffer[i]));
    if (count < buffer.size()) return events;
  }
}

}  // namespace hatchlight::evdev
