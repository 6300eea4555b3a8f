#include "hid/hidraw_node.h"

#include <fcntl.h>
#include <linux/hidraw.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace hatchlight::hid {

namespace {

// Largest report the kernel hands out (HID_MAX_BUFFER_SIZE).
constexpr std::size_t kMaxReportBytes = 16384;

std::runtime_error node_error(const std::string& path, const std::string& what) {
  return std::runtime_error("hid: " + path + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

HidrawNode::HidrawNode(const std::string& path)
    : fd_(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)) {
  if (!fd_.valid()) throw node_error(path, "cannot open");
  info_.path = path;
  hidraw_devinfo devinfo{};
  if (ioctl(fd_.get(), HIDIOCGRAWINFO, &devinfo) < 0) throw node_error(path, "not a hidraw node");
  info_.vendor_id = static_cast<std::uint16_t>(devinfo.vendor);
  info_.product_id = static_cast<std::uint16_t>(devinfo.product);
  std::array<char, 256> name{};
  if (ioctl(fd_.get(), HIDIOCGRAWNAME(name.size() - 1), name.data()) >= 0) info_.name = name.data();
  int size = 0;
  auto descriptor = std::make_unique<hidraw_report_descriptor>();
  if (ioctl(fd_.get(), HIDIOCGRDESCSIZE, &size) < 0 || size < 0 || size > HID_MAX_DESCRIPTOR_SIZE) {
    throw node_error(path, "cannot read the report descriptor size");
  }
  descriptor->size = static_cast<std::uint32_t>(size);
  if (ioctl(fd_.get(), HIDIOCGRDESC, descriptor.get()) < 0)
    throw node_error(path, "cannot read the report descriptor");
  info_.report_descriptor.assign(descriptor->value, descriptor->value + size);
}

HidrawNode::HidrawNode(control::UniqueFd fd, HidrawInfo info)
    : fd_(std::move(fd)), info_(std::move(info)) {}

HidrawRead HidrawNode::read() {
  std::vector<std::uint8_t> report(kMaxReportBytes);
  const ssize_t length = ::read(fd_.get(), report.data(), report.size());
  if (length < 0 && (errno == EAGAIN || errno == EINTR)) return HidrawNothing{};
  if (length <= 0) return HidrawGone{};  // ENODEV after an unplug; 0 is end of file
  report.resize(static_cast<std::size_t>(length));
  return report;
}

}  // namespace hatchlight::hid
