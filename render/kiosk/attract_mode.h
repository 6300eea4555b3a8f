#pragma once
// Attract mode: when nobody has touched a control for `idle_minutes`, the light drifts slowly
// round the scene (light.azimuth advances at `azimuth_deg_per_s`) until the next input.
// Pure logic on monotonic nanoseconds; the kiosk loop feeds it inputs and applies the azimuth.
#include <cstdint>
#include <optional>

namespace hatchlight::app {

struct AttractSettings {
  double idle_minutes = 0.0;       // 0: off
  double azimuth_deg_per_s = 3.0;  // negative: clockwise seen from above
  bool enabled() const { return idle_minutes > 0.0 && azimuth_deg_per_s != 0.0; }
  bool operator==(const AttractSettings&) const = default;
};

class AttractMode {
 public:
  // How often the drift moves the light while it runs (about 30 updates per second).
  static constexpr int kStepMs = 33;

  AttractMode(AttractSettings settings, uint64_t now_ns);

  // New settings (config reload). The idle clock keeps running; a drift that the new settings
  // turn off stops, one that continues keeps its position and takes the new speed from now.
  void set_settings(AttractSettings settings, uint64_t now_ns);
  const AttractSettings& settings() const { return settings_; }

  // A control input: the drift stops and the idle clock starts again.
  void on_input(uint64_t now_ns);

  // The azimuth (degrees, [0, 360)) the light should have at `now_ns`, or nothing while the
  // exhibit is not idle long enough. `current_deg` is the light's azimuth now: a drift starts
  // from wherever the last visitor left the light.
  std::optional<double> azimuth_at(uint64_t now_ns, double current_deg);

  bool drifting() const { return drift_.has_value(); }

  // Milliseconds until azimuth_at() next has something to do; -1 when never (off).
  int timeout_ms(uint64_t now_ns) const;

 private:
  struct Drift {
    uint64_t start_ns;
    double start_deg;
  };
  uint64_t idle_ns() const;

  AttractSettings settings_;
  uint64_t last_input_ns_;
  std::optional<Drift> drift_;
};

}  // namespace hatchlight::app
