#pragma once
// A configured HID controller, open: a reader thread reads its reports (through hidapi in the
// daemon) and wakes the poll() loop through an eventfd; here they are decoded, with the time
// each was read, and routed to inputs. A read error (an unplug) arrives the same way and
// marks the source gone.
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "hid/hid_inputs.h"
#include "hid/report_reader.h"
#include "hid/report_reader_thread.h"
#include "inputd/event_source.h"

namespace hatchlight::inputd {

class HidSource : public EventSource {
 public:
  // How long one read waits before the reader thread looks at its stop flag: what closing the
  // source may wait, and (10 per second) the idle wakeups of each open controller.
  static constexpr std::chrono::milliseconds kReadTimeout{100};

  // `path` names the device in logs. Starts the reader thread.
  HidSource(std::unique_ptr<hid::ReportReader> reader, std::string path,
            hid::ReportDescriptor descriptor, std::vector<hid::HidRoute> routes);

  std::vector<int> fds() const override { return {reader_.fd()}; }
  std::vector<mapping::TimedInput> on_readable(std::int64_t now_ns) override;
  bool gone() const override { return gone_; }
  const std::string& node() const override { return path_; }

 private:
  std::string path_;
  hid::ReportDescriptor descriptor_;
  hid::HidInputs inputs_;
  bool gone_ = false;
  bool warned_bad_report_ = false;  // a malformed report is logged once per device
  hid::ReportReaderThread reader_;  // last: stops before what it feeds goes away
};

}  // namespace hatchlight::inputd
