#pragma once
// A ReportReader on a thread of its own, for the daemon's poll() loop: hidapi 0.13 hands out
// no file descriptor to poll, so this thread blocks in the read and an eventfd wakes the loop.
// Each report is stamped with CLOCK_MONOTONIC as its read returns. The thread ends at
// DeviceGone (delivered through the same eventfd), or within one read timeout of destruction.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "control/util/unique_fd.h"
#include "hid/report_reader.h"

namespace hatchlight::hid {

struct TimedReport {
  std::int64_t t_ns = 0;  // CLOCK_MONOTONIC when the read returned it
  std::vector<std::uint8_t> bytes;
};

struct ReportBatch {
  std::vector<TimedReport> reports;  // oldest first
  std::size_t dropped = 0;           // reports lost since the last batch: the queue was full
  std::optional<std::string> gone;   // the device went away (why); no reports follow
};

class ReportReaderThread {
 public:
  // Reports wait for take() in a queue of at most this many (a full queue drops new reports,
  // as the kernel's hidraw buffer does), so a stalled loop cannot grow the daemon without bound.
  static constexpr std::size_t kMaxPendingReports = 1024;

  // Starts the thread. Throws std::runtime_error if the eventfd cannot be made.
  ReportReaderThread(std::unique_ptr<ReportReader> reader, std::chrono::milliseconds read_timeout);
  ReportReaderThread(const ReportReaderThread&) = delete;
  ReportReaderThread& operator=(const ReportReaderThread&) = delete;
  // Stops and joins the thread, then closes the reader.
  ~ReportReaderThread();

  // Readable (POLLIN) while reports or the end wait to be taken.
  int fd() const { return event_fd_.get(); }
  // What the thread has read since the last call. Never blocks.
  ReportBatch take();

 private:
  void run();
  void hand_over(ReportRead read, std::int64_t t_ns);

  std::unique_ptr<ReportReader> reader_;
  std::chrono::milliseconds read_timeout_;
  control::UniqueFd event_fd_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  ReportBatch pending_;  // guarded by mutex_
  std::thread thread_;   // last: starts once everything it uses exists
};

}  // namespace hatchlight::hid
