#include "inputd/hid_source.h"

#include <spdlog/spdlog.h>

#include "hid/report_decoder.h"

namespace hatchlight::inputd {

HidSource::HidSource(std::unique_ptr<hid::ReportReader> reader, std::string path,
                     hid::ReportDescriptor descriptor, std::vector<hid::HidRoute> routes)
    : path_(std::move(path)),
      descriptor_(std::move(descriptor)),
      inputs_(descriptor_, std::move(routes)),
      reader_(std::move(reader), kReadTimeout) {}

std::vector<mapping::TimedInput> HidSource::on_readable(std::int64_t /*now_ns*/) {
  std::vector<mapping::TimedInput> out;
  if (gone_) return out;
  hid::ReportBatch batch = reader_.take();
  if (batch.dropped > 0)
    spdlog::warn("hid: {}: {} reports lost: the daemon fell behind", path_, batch.dropped);
  for (const hid::TimedReport& report : batch.reports) {
    try {
      for (mapping::TimedInput& input :
           inputs_.on_report(hid::decode_input_report(descriptor_, report.bytes), report.t_ns)) {
        out.push_back(std::move(input));
      }
    } catch (const hid::ReportDecodeError& error) {
      if (!warned_bad_report_) spdlog::warn("hid: {}: report ignored: {}", path_, error.what());
      warned_bad_report_ = true;
    }
  }
  if (batch.gone) {
    spdlog::info("hid: {}: {}", path_, *batch.gone);
    gone_ = true;
  }
  return out;
}

}  // namespace hatchlight::inputd
