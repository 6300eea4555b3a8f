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
  // latency: input to frame submitted; wait: input to the start of the frame that shows it
  // (latency minus that frame's render time).
  void add_input(double latency_ms, double wait_ms) {
    latency_ms_.push_back(latency_ms);
    wait_ms_.push_back(wait_ms);
  }
  size_t frames() const { return frame_ms_.size(); }
  double median_frame_ms() const { return percentile(frame_ms_, 50.0); }
  double p95_frame_ms() const { return percentile(frame_ms_, 95.0); }
  double median_latency_ms() const { return percentile(latency_ms_, 50.0); }
  double p99_latency_ms() const { return percentile(latency_ms_, 99.0); }
  double p99_input_wait_ms() const { return percentile(wait_ms_, 99.0); }
  size_t latencies() const { return latency_ms_.size(); }
  // The main job's summary line: frames, median and p95 frame time, technique.
  std::string summary(const std::string& technique, long peak_rss_kb) const;

 private:
  std::vector<double> frame_ms_;
  std::vector<double> latency_ms_;
  std::vector<double> wait_ms_;
};

long peak_rss_kb();  // this process, from getrusage

}  // namespace hatchlight::frame
