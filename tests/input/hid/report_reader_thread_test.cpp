// The reader thread and eventfd between a ReportReader and the daemon's poll() loop, driven
// by scripted readers: recorded reports and a simulated unplug go through the same thread and
// eventfd as a hidapi device's.
#include "hid/report_reader_thread.h"

#include <gtest/gtest.h>
#include <poll.h>
#include <pthread.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "control/util/monotonic_clock.h"
#include "hid/hid_recording.h"
#include "scripted_report_reader.h"

namespace hatchlight::hid {
namespace {

using std::chrono::milliseconds;

constexpr milliseconds kReadTimeout{20};

bool readable(int fd, int wait_ms) {
  pollfd entry{fd, POLLIN, 0};
  return poll(&entry, 1, wait_ms) == 1 && (entry.revents & POLLIN) != 0;
}

// Waits on the fd as the daemon does and collects batches until the device is gone.
ReportBatch take_until_gone(ReportReaderThread& thread) {
  ReportBatch all;
  while (!all.gone) {
    if (!readable(thread.fd(), 10'000)) {
      ADD_FAILURE() << "no wakeup in 10 s";
      break;
    }
    ReportBatch batch = thread.take();
    for (TimedReport& report : batch.reports) all.reports.push_back(std::move(report));
    all.dropped += batch.dropped;
    all.gone = batch.gone;
  }
  return all;
}

TEST(ReportReaderThread, WakesTheLoopOnlyWhenAReportCame) {
  auto script = std::make_shared<ReportScript>();
  ReportReaderThread thread(std::make_unique<ScriptedReportReader>(script), kReadTimeout);
  EXPECT_FALSE(readable(thread.fd(), 5 * kReadTimeout.count())) << "idle reads signal nothing";

  const auto before = static_cast<std::int64_t>(control::monotonic_ns());
  script->push(std::vector<std::uint8_t>{1, 2, 3});
  ASSERT_TRUE(readable(thread.fd(), 10'000));
  const auto woken = static_cast<std::int64_t>(control::monotonic_ns());
  const ReportBatch batch = thread.take();
  ASSERT_EQ(batch.reports.size(), 1u);
  EXPECT_EQ(batch.reports[0].bytes, (std::vector<std::uint8_t>{1, 2, 3}));
  EXPECT_GE(batch.reports[0].t_ns, before);
  EXPECT_LE(batch.reports[0].t_ns, woken) << "stamped when read, before the loop woke";
  EXPECT_FALSE(batch.gone);
  EXPECT_FALSE(readable(thread.fd(), 0)) << "take() resets the eventfd";
  EXPECT_TRUE(thread.take().reports.empty());
}

TEST(ReportReaderThread, RecordedReportsThenAnUnplugArriveInOrder) {
  const std::filesystem::path file =
      std::filesystem::path(HATCHLIGHT_SHARED_DATA_DIR) / "hid" / "apple-ir-remote_05ac_8242.hid";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " not present (shared data)";
  std::ifstream in(file);
  const HidRecording recording = read_hid_recording(in, file.filename().string());
  ASSERT_FALSE(recording.reports.empty());

  auto script = std::make_shared<ReportScript>();
  std::vector<TimedReport> received;
  {
    ReportReaderThread thread(std::make_unique<ScriptedReportReader>(script), kReadTimeout);
    for (const RecordedReport& report : recording.reports) script->push(report.bytes);
    script->push(DeviceGone{"unplugged"});
    const ReportBatch all = take_until_gone(thread);
    EXPECT_EQ(all.gone, "unplugged");
    EXPECT_EQ(all.dropped, 0u);
    received = all.reports;
  }
  ASSERT_EQ(received.size(), recording.reports.size());
  for (std::size_t i = 0; i < received.size(); ++i) {
    EXPECT_EQ(received[i].bytes, recording.reports[i].bytes) << "report " << i;
    if (i > 0) {
      EXPECT_GE(received[i].t_ns, received[i - 1].t_ns);
    }
  }
  EXPECT_EQ(script->reads(), static_cast<int>(recording.reports.size()) + 1)
      << "the thread stops reading at the unplug";
  EXPECT_TRUE(script->closed());
}

TEST(ReportReaderThread, ClosingAnIdleDeviceStopsTheThreadThenClosesTheReader) {
  auto script = std::make_shared<ReportScript>();
  {
    ReportReaderThread thread(std::make_unique<ScriptedReportReader>(script), kReadTimeout);
    while (script->reads() < 3) std::this_thread::sleep_for(kReadTimeout);
    EXPECT_FALSE(script->closed());
  }  // a hang here is the failure
  EXPECT_TRUE(script->closed());
  const int reads = script->reads();
  for (milliseconds timeout : script->timeouts()) EXPECT_EQ(timeout, kReadTimeout);
  std::this_thread::sleep_for(3 * kReadTimeout);
  EXPECT_EQ(script->reads(), reads) << "no read after the close";
}

TEST(ReportReaderThread, AReaderThatThrowsIsAGoneDeviceWithItsMessage) {
  struct FailingReader : ReportReader {
    ReportRead read_report(milliseconds) override {
      throw std::runtime_error("hid: /dev/hidraw9: bus error");
    }
  };
  ReportReaderThread thread(std::make_unique<FailingReader>(), kReadTimeout);
  EXPECT_EQ(take_until_gone(thread).gone, "hid: /dev/hidraw9: bus error");
}

TEST(ReportReaderThread, ReadsWithSignalsBlockedSoAStopSignalCannotFailARead) {
  struct SignalMaskReader : ReportReader {
    ReportRead read_report(milliseconds) override {
      sigset_t mask;
      pthread_sigmask(SIG_BLOCK, nullptr, &mask);
      return DeviceGone{sigismember(&mask, SIGTERM) == 1 && sigismember(&mask, SIGINT) == 1
                            ? "blocked"
                            : "not blocked"};
    }
  };
  ReportReaderThread thread(std::make_unique<SignalMaskReader>(), kReadTimeout);
  EXPECT_EQ(take_until_gone(thread).gone, "blocked");
  sigset_t mask;
  pthread_sigmask(SIG_BLOCK, nullptr, &mask);
  EXPECT_EQ(sigismember(&mask, SIGTERM), 0) << "the creating thread's mask is left as it was";
}

TEST(ReportReaderThread, AFullQueueDropsNewReportsAndCountsThem) {
  auto script = std::make_shared<ReportScript>();
  constexpr std::size_t kExtra = 10;
  for (std::size_t i = 0; i < ReportReaderThread::kMaxPendingReports + kExtra; ++i)
    script->push(std::vector<std::uint8_t>{static_cast<std::uint8_t>(i)});
  script->push(DeviceGone{"unplugged"});
  ReportReaderThread thread(std::make_unique<ScriptedReportReader>(script), kReadTimeout);
  script->wait_until_read();  // every report handed over before the loop takes any
  const ReportBatch all = take_until_gone(thread);
  ASSERT_EQ(all.reports.size(), ReportReaderThread::kMaxPendingReports);
  EXPECT_EQ(all.dropped, kExtra);
  EXPECT_EQ(all.reports.back().bytes[0],
            static_cast<std::uint8_t>(ReportReaderThread::kMaxPendingReports - 1))
      << "the oldest are kept";
}

}  // namespace
}  // namespace hatchlight::hid
