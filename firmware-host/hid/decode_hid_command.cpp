#include "hid/decode_hid_command.h"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "control/util/input_file.h"
#include "hid/hid_recording.h"
#include "hid/report_decoder.h"
#include "hid/report_descriptor.h"

namespace hatchlight::hid {

namespace {

// Unusable input (unreadable file, bad recording or descriptor); 1 means some reports
// were rejected but the rest were decoded.
constexpr int kBadInputExitCode = 2;
constexpr int kRejectedReportsExitCode = 1;

nlohmann::ordered_json report_json(std::int64_t t_us, const DecodedReport& report) {
  nlohmann::ordered_json fields = nlohmann::ordered_json::array();
  for (const DecodedField& field : report.fields) {
    fields.push_back({{"page", field.page},
                      {"usage", field.usage},
                      {"value", field.is_null ? nlohmann::ordered_json(nullptr)
                                              : nlohmann::ordered_json(field.value)},
                      {"relative", field.relative}});
  }
  return {{"t", static_cast<double>(t_us) / 1e6},
          {"report_id", report.report_id},
          {"fields", std::move(fields)}};
}

void decode_recording(const std::string& path) {
  auto text = util::read_input_file(path, kMaxHidRecordingBytes, "a hid-recorder file");
  if (!text) {
    std::cerr << "decode-hid: " << text.error().describe() << '\n';
    throw CLI::RuntimeError(kBadInputExitCode);
  }
  HidRecording recording;
  ReportDescriptor descriptor;
  try {
    std::istringstream file(std::move(text).value());
    recording = read_hid_recording(file, path);
    descriptor = parse_report_descriptor(recording.report_descriptor);
  } catch (const HidRecordingError& error) {
    std::cerr << "decode-hid: " << error.what() << '\n';
    throw CLI::RuntimeError(kBadInputExitCode);
  } catch (const DescriptorError& error) {
    std::cerr << "decode-hid: " << path << ": report descriptor: " << error.what() << '\n';
    throw CLI::RuntimeError(kBadInputExitCode);
  }
  int rejected = 0;
  for (const RecordedReport& recorded : recording.reports) {
    try {
      std::cout
          << report_json(recorded.t_us, decode_input_report(descriptor, recorded.bytes)).dump()
          << '\n';
    } catch (const ReportDecodeError& error) {
      std::cerr << "decode-hid: " << path << ":" << recorded.source_line
                << ": report: " << error.what() << '\n';
      ++rejected;
    }
  }
  std::cout << std::flush;
  if (rejected > 0) throw CLI::RuntimeError(kRejectedReportsExitCode);
}

}  // namespace

void add_decode_hid_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "decode-hid", "Decode an hid-recorder file: one JSON object per input report (E: line)");
  command->add_option("FILE", *path, "hid-recorder file (R:, N:, I:, E: lines)")->required();
  command->callback([path] { decode_recording(*path); });
}

}  // namespace hatchlight::hid
