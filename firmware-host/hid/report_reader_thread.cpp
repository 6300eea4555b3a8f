#include "hid/report_reader_thread.h"

#include <pthread.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <utility>

#include "control/util/monotonic_clock.h"

namespace hatchlight::hid {

ReportReaderThread::ReportReaderThread(std::unique_ptr<ReportReader> reader,
                                       std::chrono::milliseconds read_timeout)
    : reader_(std::move(reader)),
      read_timeout_(read_timeout),
      event_fd_(eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {
  if (!event_fd_.valid())
    throw std::runtime_error(std::string("hid: eventfd: ") + std::strerror(errno));
  // The thread starts with every signal blocked, so the daemon's SIGTERM goes to the loop's
  // thread (whose poll() it interrupts) and never interrupts a read here: hidapi would report
  // that EINTR as a read error, and the device would be dropped as if unplugged.
  sigset_t all;
  sigset_t before;
  sigfillset(&all);
  pthread_sigmask(SIG_SETMASK, &all, &before);
  try {
    thread_ = std::thread([this] { run(); });
  } catch (...) {
    pthread_sigmask(SIG_SETMASK, &before, nullptr);
    throw;
  }
  pthread_sigmask(SIG_SETMASK, &before, nullptr);
}

ReportReaderThread::~ReportReaderThread() {
  stop_ = true;
  thread_.join();
}

ReportBatch ReportReaderThread::take() {
  // Reset the eventfd before taking the queue: a report queued in between leaves it readable
  // (at worst one wakeup finds an empty batch), never a report without a wakeup.
  std::uint64_t count = 0;
  [[maybe_unused]] const ssize_t drained = ::read(event_fd_.get(), &count, sizeof count);
  std::lock_guard lock(mutex_);
  return std::exchange(pending_, ReportBatch{});
}

void ReportReaderThread::run() {
  while (!stop_) {
    ReportRead read = ReadTimedOut{};
    try {
      read = reader_->read_report(read_timeout_);
    } catch (const std::exception& error) {
      read = DeviceGone{error.what()};
    }
    if (std::holds_alternative<ReadTimedOut>(read)) continue;
    const bool gone = std::holds_alternative<DeviceGone>(read);
    hand_over(std::move(read), static_cast<std::int64_t>(control::monotonic_ns()));
    if (gone) return;
  }
}

void ReportReaderThread::hand_over(ReportRead read, std::int64_t t_ns) {
  {
    std::lock_guard lock(mutex_);
    if (auto* gone = std::get_if<DeviceGone>(&read)) {
      pending_.gone = std::move(gone->why);
    } else if (pending_.reports.size() < kMaxPendingReports) {
      pending_.reports.push_back({t_ns, std::move(std::get<std::vector<std::uint8_t>>(read))});
    } else {
      ++pending_.dropped;
    }
  }
  const std::uint64_t one = 1;
  // Only a counter at its maximum refuses a write, and then the fd is readable anyway.
  [[maybe_unused]] const ssize_t written = ::write(event_fd_.get(), &one, sizeof one);
}

}  // namespace hatchlight::hid
