#include "camera/frame_pacer.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <sys/timerfd.h>
#include <unistd.h>

namespace hatchlight::camera {

FramePacer::FramePacer(double frames_per_s) {
  if (!(frames_per_s > 0.0 && frames_per_s <= 1000.0)) {
    throw std::runtime_error("frame rate must be in (0, 1000] frames/s");
  }
  fd_.reset(timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC));
  if (fd_.get() < 0)
    throw std::runtime_error(std::string("timerfd_create: ") + std::strerror(errno));
  const auto period_ns = static_cast<long long>(std::llround(1e9 / frames_per_s));
  itimerspec spec{};
  spec.it_interval.tv_sec = static_cast<time_t>(period_ns / 1'000'000'000);
  spec.it_interval.tv_nsec = static_cast<long>(period_ns % 1'000'000'000);
  spec.it_value = spec.it_interval;
  if (timerfd_settime(fd_.get(), 0, &spec, nullptr) != 0) {
    throw std::runtime_error(std::string("timerfd_settime: ") + std::strerror(errno));
  }
}

std::uint64_t FramePacer::take_ticks() {
  std::uint64_t ticks = 0;
  if (::read(fd_.get(), &ticks, sizeof ticks) != static_cast<ssize_t>(sizeof ticks)) return 0;
  return ticks;
}

}  // namespace hatchlight::camera
