#pragma once
// A ReportReader that plays a script the test writes while the reader thread reads: each step
// (a report, or the end: a simulated unplug) is one read; with no step waiting a read waits
// out its timeout, as an idle device does.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "hid/report_reader.h"

namespace hatchlight::hid {

class ReportScript {
 public:
  void push(ReportRead step) {
    {
      std::lock_guard lock(mutex_);
      steps_.push_back(std::move(step));
    }
    changed_.notify_all();
  }
  // Blocks until the reader has taken every step pushed so far.
  void wait_until_read() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return steps_.empty(); });
  }
  ReportRead next(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    ++reads_;
    timeouts_.push_back(timeout);
    if (!changed_.wait_for(lock, timeout, [&] { return !steps_.empty(); })) return ReadTimedOut{};
    ReportRead step = std::move(steps_.front());
    steps_.pop_front();
    changed_.notify_all();
    return step;
  }
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  int reads() const {
    std::lock_guard lock(mutex_);
    return reads_;
  }
  std::vector<std::chrono::milliseconds> timeouts() const {
    std::lock_guard lock(mutex_);
    return timeouts_;
  }
  bool closed() const {
    std::lock_guard lock(mutex_);
    return closed_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<ReportRead> steps_;
  int reads_ = 0;
  std::vector<std::chrono::milliseconds> timeouts_;
  bool closed_ = false;
};

class ScriptedReportReader : public ReportReader {
 public:
  explicit ScriptedReportReader(std::shared_ptr<ReportScript> script)
      : script_(std::move(script)) {}
  ~ScriptedReportReader() override { script_->close(); }
  ReportRead read_report(std::chrono::milliseconds timeout) override {
    return script_->next(timeout);
  }

 private:
  std::shared_ptr<ReportScript> script_;
};

}  // namespace hatchlight::hid
