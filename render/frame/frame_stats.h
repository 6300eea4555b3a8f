#pragma once
// Frame times and input-to-frame latencies, summarised as median and p95/p99.
#include <cstdint>
#include <string>
#include <vector>

namespace hatchlight::frame {

// Nearest-rank percentile (p in [0, 100]) of `values`; 0 when empty.
double percentile(std::vector<double> values, double p);

class FrameStats {
 public:
  void add_frame_ms(double ms) { frame_ms_.push_back(ms); }
  void add_latency_ms(double ms) { latency_ms_.push_back(ms); }
  size_t frames() const { return frame_ms_.size(); }
  double median_frame_ms() const { return percentile(frame_ms_, 50.0); }
  double p95_frame_ms() const { return percentile(frame_ms_, 95.0); }
  double median_latency_ms() const { return percentile(latency_ms_, 50.0); }
  double p99_latency_ms() const { return percentile(latency_ms_, 99.0); }
  size_t latencies() const { return latency_ms_.size(); }
  // The main job's summary line: frames, median and p95 frame time, technique.
  std::string summary(const std::string& technique, long peak_rss_kb) const;

 private:
  std::vector<double> frame_ms_;
  std::vector<double> latency_ms_;
};

long peak_rss_kb();  // this process, from getrusage

}  // namespace hatchlight::frame
