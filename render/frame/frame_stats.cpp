#include "frame/frame_stats.h"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>

#include <spdlog/fmt/fmt.h>

namespace hatchlight::frame {

bool input_time_counts(std::uint64_t t_ns, std::uint64_t now_ns) {
  return t_ns <= now_ns && now_ns - t_ns <= kMaxInputAgeNs;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  size_t rank = size_t(std::ceil(p / 100.0 * double(values.size())));
  return values[std::clamp<size_t>(rank, 1, values.size()) - 1];
}

std::string FrameStats::summary(const std::string& technique, long rss_kb) const {
  return fmt::format("frames={} median_ms={:.1f} p95_ms={:.1f} technique={} peak_rss_mb={:.0f}",
                     frames(), median_frame_ms(), p95_frame_ms(), technique,
                     double(rss_kb) / 1024.0);
}

long peak_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

}  // namespace hatchlight::frame
