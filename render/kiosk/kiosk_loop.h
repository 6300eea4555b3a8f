#pragma once
// The kiosk's event loop: control requests in, frames out, poll() in between. It never
// draws a frame nobody asked for, and it keeps the last good control state whatever
// clients send or however often they come and go.
#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kiosk/attract_mode.h"
#ifdef HATCHLIGHT_HAVE_MIXED
#include "kiosk/plate_feed.h"
#endif
#include "kiosk/exhibit.h"
#include "kiosk/power_schedule.h"
#include "kiosk/renderer_config.h"
#include "kiosk/room_member.h"
#include "kiosk/scene_load.h"
#include "control/util/service_notifier.h"
#include "control/transport/server.h"
#include "frame/frame_stats.h"

namespace hatchlight::app {

struct KioskOptions {
  std::string socket_path;
  std::optional<gid_t> allowed_gid;  // besides root and our own uid
  std::string record_dir;  // when set, every drawn frame is also written as frame-NNNN.png
  RendererConfig config;   // the settings the exhibit was opened with
  // SIGHUP re-reads the settings with this (throws ConfigError); empty: no settings file.
  std::function<RendererConfig()> reload_config;
  std::vector<std::string> scene_overrides;  // --set K=V, applied over a reloaded scene too
  // The wall clock the opening hours are read on; tests give their own.
  std::function<std::chrono::system_clock::time_point()> wall_clock = [] {
    return std::chrono::system_clock::now();
  };
};

class KioskLoop final : public control::RequestHandler {
 public:
  KioskLoop(Exhibit exhibit, KioskOptions options);
  // Runs until SIGINT or SIGTERM (SIGHUP reloads the settings); returns the exit status.
  int run();
  const frame::FrameStats& stats() const { return stats_; }
  std::string techniques_shown() const;

  std::optional<control::Reply> handle(control::ClientId client,
                                       const control::Request& request) override;
  void on_disconnect(control::ClientId client) override;

 private:
  void draw_frame();
  void reload();
  // A client waiting for the answer to its `set scene=`: the reply comes once that scene is
  // shown, failed to load, or was superseded by a newer request.
  struct SceneAsker {
    control::ClientId client;
    uint64_t seq;
  };
  struct SceneRequest {
    // Who asked, as the log says it: "reload" (SIGHUP's exhibit.scene), "control" (the
    // socket), "mqtt" (the room), "attract mode".
    std::string_view asked_by = "reload";
    std::vector<SceneAsker> askers;
    // The pairs of the `set` that asked for the scene: applied at once to the shown scene, and
    // again over the new one's own [controls] when it is swapped in.
    control::Update carried;
  };
  // The one way to ask for another scene (SIGHUP's exhibit.scene, `set scene=` on the socket or
  // the room, the attract rotation): it loads beside the shown one. While a load runs, the
  // newest request waits for it to finish and then replaces it (the worker cannot be stopped
  // mid-read, and never more than one runs: memory holds the shown scene and one new one);
  // asking for the shown scene drops the running load when it is done. `askers` are answered
  // when this request ends.
  void request_scene(const std::string& name, SceneRequest request);
  // One piece of a pending scene load; swaps the new scene in when it is complete.
  void advance_scene_load();
  // Answers the request's askers: ok with the scene shown, or why not (field `scene`).
  void answer_scene(SceneRequest& request, const std::optional<std::string>& why_not);
  // Merges `request` into `into` (both ask for the same scene).
  static void join_scene_request(SceneRequest& into, SceneRequest request);
  void rotate_scene();  // attract mode: the next scene of [attract] scenes when its turn came
  void drift_light();
  // The power the schedule or an override gives now: the control state's `power` follows it,
  // and when it changed (and no page flip is in flight) the display is switched, attract mode
  // waits afresh, the input daemons are told (`ok 0 power=…`) and, waking, the frame redrawn.
  void follow_power();
  void answer_screenshots();
  std::vector<control::ReplyField> status_fields() const;
  std::string devices_field() const;         // "gpio.knob0:connected,hid.dial:absent", or "none"
  std::string absent_reasons_field() const;  // "camera.flashlight:camera%20plugin...", or "none"
  std::string unavailable_field() const;     // techniques that failed to build here, or "none"
  // Applies what the room's control topic brought, publishes this kiosk's status when due.
  void service_room(const std::vector<pollfd>& fds);
#ifdef HATCHLIGHT_HAVE_MIXED
  // mode=mixed: opens the scene's plate feed (once per scene; a failure is said once) and
  // closes it when the mode leaves mixed.
  void follow_mode();
  std::optional<PlateFeed> plate_feed_;
  bool plate_feed_failed_ = false;  // for the scene shown now
#endif

  Exhibit exhibit_;
  KioskOptions options_;
  control::ControlServer server_;
  frame::FrameStats stats_;
  util::ServiceNotifier service_;
  AttractMode attract_;
  uint64_t started_ns_;
  GlDevice gl_device_;  // for status: which GPU and driver this kiosk draws with
  std::deque<uint64_t> recent_frame_end_ns_;  // the last second's frames, for fps
  std::vector<uint64_t> input_times_ns_;      // inputs applied since the last frame
  struct PendingScreenshot {
    control::ClientId client;
    uint64_t seq;
  };
  std::vector<PendingScreenshot> screenshots_;
  // What each connected input daemon last said about its devices; gone with the connection.
  std::map<control::ClientId, std::vector<control::DevicePresence>> devices_;
  std::string shown_scene_;  // name or path of the scene on screen
  // The shown scene came from `set scene=` or the rotation, not from exhibit.scene: a reload
  // that leaves exhibit.scene as it was keeps it.
  bool scene_set_at_run_time_ = false;
  std::optional<SceneLoad> scene_load_;  // a new scene, loading beside the shown one
  SceneRequest scene_load_request_;
  std::optional<std::string> queued_scene_;  // asked for while scene_load_ ran: loaded after it
  SceneRequest queued_scene_request_;
  uint64_t scene_load_started_ns_ = 0;
  int frames_while_loading_ = 0;  // drawn with the old scene during the load, for the log
  std::vector<std::string> techniques_shown_;
  int frames_recorded_ = 0;
  std::optional<RoomMember> room_;  // [mqtt] enabled: this kiosk follows the room's control
  PowerSchedule power_schedule_;
  Power power_;                   // as of the last follow_power()
  bool display_on_ = true;        // what the display was last switched to
  bool said_room_power_ = false;  // the room's `power` is ignored: said once
};

}  // namespace hatchlight::app
