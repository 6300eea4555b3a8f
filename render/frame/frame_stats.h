#pragma once
// Frame times and input-to-frame latencies, summarised as median and p95/p99.
#include <cstdint>
#include <string>
#include <vector>

namespace hatchlight::frame {

// An input's t_ns is the sender's word (CLOCK_MONOTONIC): it counts into the latency figures
// only within [now - kMaxInputAgeNs, now]. 60 s is far beyond any real input-to-frame time; one
// input stamped from a wrong clock (`t_ns=1`) would otherwise make the median hours. Past it the
// input still applies and is counted as ignored (FrameStats::add_ignored_input).
inline constexpr std::uint64_t kMaxInputAgeNs = 60'000'000'000ull;
bool input_time_counts(std::uint64_t t_ns, std::uint64_t now_ns);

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
  // An input whose t_ns failed input_time_counts(): applied, not in the latency figures.
  void add_ignored_input() { ++ignored_inputs_; }
  size_t ignored_inputs() const { return ignored_inputs_; }
  // The main job's summary line: frames, median and p95 frame time, technique.
  std::string summary(const std::string& technique, long peak_rss_kb) const;

 private:
  std::vector<double> frame_ms_;
  std::vector<double> latency_ms_;
  std::vector<double> wait_ms_;
  size_t ignored_inputs_ = 0;
};

long peak_rss_kb();  // this process, from getrusage

}  // namespace hatchlight::frame
