#pragma once
// Attract mode: when nobody has touched a control for `idle_minutes`, the light drifts slowly
// round the scene (light.azimuth advances at `azimuth_deg_per_s`) until the next input, and,
// with `scenes`, the exhibit shows each of them in turn for `dwell_minutes`. Pure logic on
// monotonic nanoseconds; the kiosk loop feeds it inputs, applies the azimuth and asks for the
// scenes.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hatchlight::app {

struct AttractSettings {
  double idle_minutes = 0.0;        // 0: off
  double azimuth_deg_per_s = 3.0;   // negative: clockwise seen from above
  std::vector<std::string> scenes;  // names or paths shown in turn while idle; empty: no rotation
  double dwell_minutes = 5.0;       // how long each of `scenes` is shown before the next
  // The light drifts while idle.
  bool enabled() const { return idle_minutes > 0.0 && azimuth_deg_per_s != 0.0; }
  // The scenes rotate while idle.
  bool rotates() const { return idle_minutes > 0.0 && !scenes.empty(); }
  bool operator==(const AttractSettings&) const = default;
};

class AttractMode {
 public:
  // How often the drift moves the light while it runs (about 30 updates per second).
  static constexpr int kStepMs = 33;

  AttractMode(AttractSettings settings, uint64_t now_ns);

  // New settings (config reload). The idle clock keeps running; a drift that the new settings
  // turn off stops, one that continues keeps its position and takes the new speed from now;
  // the shown scene gets a whole dwell from now (or from when the exhibit becomes idle).
  void set_settings(AttractSettings settings, uint64_t now_ns);
  const AttractSettings& settings() const { return settings_; }

  // A control input: the drift stops and the idle clock starts again.
  void on_input(uint64_t now_ns);

  // The azimuth (degrees, [0, 360)) the light should have at `now_ns`, or nothing while the
  // exhibit is not idle long enough. `current_deg` is the light's azimuth now: a drift starts
  // from wherever the last visitor left the light.
  std::optional<double> azimuth_at(uint64_t now_ns, double current_deg);

  bool drifting() const { return drift_.has_value(); }

  // The scene to ask for at `now_ns`, or nothing. Once the exhibit is idle, the scene shown
  // then stays `dwell_minutes`; then the one after `shown` in `scenes` is due (the first when
  // `shown` is none of them), and `dwell_minutes` later the next, until an input. Each is handed
  // out once: a scene that fails to load is not asked for again until its turn comes round.
  std::optional<std::string> scene_due(uint64_t now_ns, const std::string& shown);

  // Milliseconds until azimuth_at() or scene_due() next has something to do; -1 when never.
  int timeout_ms(uint64_t now_ns) const;

 private:
  struct Drift {
    uint64_t start_ns;
    double start_deg;
  };
  uint64_t idle_ns() const;
  // The first scene change after an input: idle, then one dwell of the scene shown then.
  uint64_t first_scene_change_ns() const;

  AttractSettings settings_;
  uint64_t last_input_ns_;
  uint64_t next_scene_ns_;  // when scene_due() next hands out a scene (settings_.rotates())
  std::optional<Drift> drift_;
};

}  // namespace hatchlight::app
