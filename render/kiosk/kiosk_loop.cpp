#include "kiosk/kiosk_loop.h"

#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "kiosk/auto_technique.h"
#include "kiosk/process_memory.h"
#include "control/scene_reference.h"
#include "control/text_escape.h"
#include "control/util/build_version.h"
#include "control/util/monotonic_clock.h"
#include "frame/frame_settings.h"
#include "scene/scene_controls.h"
#include "image/image_files.h"
#include "scene/model_detail.h"
#include "scene/scene.h"

namespace hatchlight::app {
namespace {

// A screenshot asked for while the display is off, or before a frame could be drawn for it.
constexpr const char* kDisplayOffMessage = "the display is off (closed); ctl set power=on to look";

// "a,b,c" for a status field or the summary line; "none" for nothing.
std::string comma_list(const std::vector<std::string>& items) {
  std::string joined;
  for (const std::string& item : items) joined += (joined.empty() ? "" : ",") + item;
  return joined.empty() ? "none" : joined;
}

// SIGINT/SIGTERM end the loop, SIGHUP reloads the settings; read through a descriptor so
// poll() sees them.
int open_signal_fd() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGHUP);
  sigprocmask(SIG_BLOCK, &signals, nullptr);
  return signalfd(-1, &signals, SFD_CLOEXEC | SFD_NONBLOCK);
}

// Before the socket opens: the first input must not wait for shader compiles.
Exhibit warmed_up(Exhibit exhibit) {
  exhibit.renderer->warm_up_techniques(exhibit.controls);
  release_freed_memory();  // what the compiles freed, before the first frame's targets fill
  return exhibit;
}

}  // namespace

KioskLoop::KioskLoop(Exhibit exhibit, KioskOptions options)
    : exhibit_(warmed_up(std::move(exhibit))),
      options_(std::move(options)),
      server_([this] {
        control::ServerOptions server_options;
        server_options.socket_path = options_.socket_path;
        server_options.allowed_gid = options_.allowed_gid;
        server_options.idle_timeout = std::chrono::seconds(options_.config.idle_timeout_s);
        return server_options;
      }()),
      attract_(options_.config.attract, control::monotonic_ns()),
      started_ns_(control::monotonic_ns()),
      gl_device_(current_gl_device()),
      shown_scene_(options_.config.scene),
      power_schedule_(options_.config.schedule) {
  if (!options_.record_dir.empty()) std::filesystem::create_directories(options_.record_dir);
  if (options_.config.mqtt.enabled) room_.emplace(options_.config.mqtt);
  choose_auto_technique(*exhibit_.renderer, options_.config.auto_technique);
}

std::optional<control::Reply> KioskLoop::handle(control::ClientId client,
                                                const control::Request& request) {
  switch (request.command) {
    case control::Command::Set: {
      control::Result<control::ChangeSet> changes = exhibit_.controls.apply(request.assignments);
      if (!changes) return control::Reply::failure(request.seq, changes.error());
      exhibit_.renderer->invalidate(frame::passes_invalidated_by(changes.value()));
      if (changes.value().contains("power")) {
        power_schedule_.set_override(
            exhibit_.controls.text("power") == "on",
            std::chrono::floor<std::chrono::seconds>(options_.wall_clock()));
        follow_power();
      }
      if (!changes.value().empty() || request.scene) {
        if (attract_.drifting()) spdlog::info("attract mode: input, the light stops drifting");
        attract_.on_input(control::monotonic_ns());
      }
      if (!changes.value().empty() && request.t_ns != 0) {
        if (frame::input_time_counts(request.t_ns, control::monotonic_ns())) {
          input_times_ns_.push_back(request.t_ns);
        } else {
          stats_.add_ignored_input();  // stamped by a clock far off: applied, not timed
        }
        if (room_) room_->local_change(changes.value());
      }
      if (!request.scene) return control::Reply::ok(request.seq);
      scene_set_at_run_time_ = true;
      request_scene(*request.scene, {"control", {{client, request.seq}}, request.assignments});
      return std::nullopt;  // answered once the scene is shown (at once if it is) or failed
    }
    case control::Command::Get:
      return control::Reply::ok(request.seq,
                                control::to_fields(exhibit_.controls.values(request.keys)));
    case control::Command::Status:
      return control::Reply::ok(request.seq, status_fields());
    case control::Command::Screenshot:
      if (!display_on_) {
        return control::Reply::failure(request.seq, {"power", kDisplayOffMessage});
      }
      screenshots_.push_back({client, request.seq});
      return std::nullopt;  // answered with the next frame shown
    case control::Command::Devices:
      devices_[client] = request.devices;
      // The daemon's heartbeat: it learns here whether to stay quiet (also told at each change).
      return control::Reply::ok(request.seq, {{"power", display_on_ ? "on" : "off"}});
  }
  return control::Reply::failure(request.seq, {"command", "unhandled command"});
}

void KioskLoop::on_disconnect(control::ClientId client) {
  std::erase_if(screenshots_, [client](const PendingScreenshot& s) { return s.client == client; });
  devices_.erase(client);
  for (SceneRequest* request : {&scene_load_request_, &queued_scene_request_}) {
    std::erase_if(request->askers, [client](const SceneAsker& a) { return a.client == client; });
  }
}

std::string KioskLoop::unavailable_field() const {
  std::vector<std::string> names;
  for (const auto& [name, why] : exhibit_.renderer->unavailable_techniques()) names.push_back(name);
  return comma_list(names);
}

std::string KioskLoop::devices_field() const {
  // Empty: no daemon connected, or one with no devices configured.
  std::vector<std::string> entries;
  for (const auto& [client, devices] : devices_) {
    for (const control::DevicePresence& device : devices) {
      entries.push_back(device.name + (device.connected ? ":connected" : ":absent"));
    }
  }
  return comma_list(entries);
}

std::string KioskLoop::absent_reasons_field() const {
  // NAME:WHY for each absent device whose daemon said why (WHY escaped: commas cannot split it).
  std::vector<std::string> entries;
  for (const auto& [client, devices] : devices_) {
    for (const control::DevicePresence& device : devices) {
      if (device.connected || device.absent_reason.empty()) continue;
      entries.push_back(device.name + ":" + control::escape_text(device.absent_reason));
    }
  }
  return comma_list(entries);
}

std::vector<control::ReplyField> KioskLoop::status_fields() const {
  uint64_t now = control::monotonic_ns();
  return {
      {"fps", fmt::format("{}", recent_frame_end_ns_.size())},
      {"frame_ms_median", fmt::format("{:.2f}", stats_.median_frame_ms())},
      {"frame_ms_p95", fmt::format("{:.2f}", stats_.p95_frame_ms())},
      {"frames", fmt::format("{}", stats_.frames())},
      {"technique", std::string(exhibit_.renderer->active_technique())},
      {"techniques_unavailable", unavailable_field()},
      {"latency_ms_median", fmt::format("{:.2f}", stats_.median_latency_ms())},
      {"latency_ms_p99", fmt::format("{:.2f}", stats_.p99_latency_ms())},
      {"latency_ignored", fmt::format("{}", stats_.ignored_inputs())},
      {"input_wait_ms_p99", fmt::format("{:.2f}", stats_.p99_input_wait_ms())},
      {"clients", fmt::format("{}", server_.client_count())},
      {"clients_output_bytes", fmt::format("{}", server_.output_bytes())},
      {"devices", devices_field()},
      {"devices_absent_why", absent_reasons_field()},
      {"platform", std::string(exhibit_.display->name())},
      {"scene", shown_scene_},
      {"triangles", scene::triangles_field(exhibit_.renderer->scene())},  // drawn/loaded
      {"scene_loading", scene_load_ ? scene_load_->scene_name() : "none"},
      {"attract", attract_.drifting()             ? "drifting"
                  : attract_.settings().enabled() ? "waiting"
                                                  : "off"},
      {"uptime_s", fmt::format("{:.1f}", double(now - started_ns_) / 1e9)},
      {"room", room_ ? room_->state() : "off"},
      {"display_connector", exhibit_.display->connector_name()},
      {"display_mode", exhibit_.display->mode_name()},
      {"rotation", fmt::format("{}", exhibit_.display->transform().rotation_deg)},
      {"mirror", std::string(platform::mirror_name(exhibit_.display->transform().mirror))},
      {"version", util::build_version()},
      {"gl_renderer", gl_device_.renderer},
      {"gl_version", gl_device_.version},
      {"power", power_.on ? "on" : "off"},
      {"power_source", std::string(power_source_name(power_.source))},
      {"power_next_change", power_.next_change ? format_local_time(*power_.next_change) : "none"},
  };
}

void KioskLoop::follow_power() {
  power_ = power_schedule_.at(std::chrono::floor<std::chrono::seconds>(options_.wall_clock()));
  const std::string state = power_.on ? "on" : "off";
  if (exhibit_.controls.text("power") != state) (void)exhibit_.controls.apply({{"power", state}});
  if (power_.on == display_on_ || !exhibit_.display->ready_for_frame()) return;
  display_on_ = power_.on;
  spdlog::info("power: {} ({}; next change {})", state, power_source_name(power_.source),
               power_.next_change ? format_local_time(*power_.next_change) : "none");
  exhibit_.display->set_power(power_.on);
  attract_.on_input(control::monotonic_ns());
  if (power_.on) exhibit_.renderer->invalidate({.shading = true});
  if (!power_.on) {
    for (const PendingScreenshot& shot : screenshots_) {
      server_.send_reply(shot.client,
                         control::Reply::failure(shot.seq, {"power", kDisplayOffMessage}));
    }
    screenshots_.clear();
#ifdef HATCHLIGHT_HAVE_MIXED
    plate_feed_.reset();  // the camera or video rests; reopened on waking
#endif
  }
  for (const auto& [client, devices] : devices_) {
    server_.send_reply(client, control::Reply::ok(0, {{"power", state}}));
  }
}

void KioskLoop::draw_frame() {
  frame::Renderer& renderer = *exhibit_.renderer;
  uint64_t start_ns = control::monotonic_ns();
  renderer.render(exhibit_.controls);
  exhibit_.display->present(picture_of(renderer));
  glFinish();
  uint64_t end_ns = control::monotonic_ns();
  stats_.add_frame_ms(double(end_ns - start_ns) / 1e6);
  if (scene_load_) ++frames_while_loading_;
  for (uint64_t input_ns : input_times_ns_) {
    if (input_ns <= start_ns) {
      stats_.add_input(double(end_ns - input_ns) / 1e6, double(start_ns - input_ns) / 1e6);
    }
  }
  input_times_ns_.clear();
  recent_frame_end_ns_.push_back(end_ns);
  while (!recent_frame_end_ns_.empty() && recent_frame_end_ns_.front() + 1000000000ull < end_ns) {
    recent_frame_end_ns_.pop_front();
  }
  std::string technique(renderer.active_technique());
  if (std::find(techniques_shown_.begin(), techniques_shown_.end(), technique) ==
      techniques_shown_.end()) {
    techniques_shown_.push_back(technique);
  }
  if (!options_.record_dir.empty()) {
    image::write_file_atomically(
        fmt::format("{}/frame-{:04d}.png", options_.record_dir, frames_recorded_++),
        image::encode_png_rgb(exhibit_.display->read_shown_rgba(picture_of(renderer)),
                              exhibit_.display->width_px(), exhibit_.display->height_px()));
  }
}

void KioskLoop::answer_screenshots() {
  if (screenshots_.empty()) return;
  const platform::DisplayPlatform& display = *exhibit_.display;
  std::vector<uint8_t> png =
      image::encode_png_rgb(display.read_shown_rgba(picture_of(*exhibit_.renderer)),
                            display.width_px(), display.height_px());
  for (const PendingScreenshot& shot : screenshots_) server_.send_png(shot.client, shot.seq, png);
  screenshots_.clear();
}

std::string KioskLoop::techniques_shown() const { return comma_list(techniques_shown_); }

void KioskLoop::reload() {
  if (!options_.reload_config) {
    spdlog::warn("reload: no settings file to re-read (started without --config)");
    return;
  }
  RendererConfig next;
  try {
    next = options_.reload_config();
  } catch (const std::exception& error) {
    spdlog::error("reload: {}; keeping the current settings", error.what());
    return;
  }
  std::vector<ConfigChange> changes = config_changes(options_.config, next);
  if (changes.empty()) spdlog::info("reload: settings unchanged");
  RendererConfig& current = options_.config;
  for (const ConfigChange& change : changes) {
    if (!change.live) {
      spdlog::warn("reload: {} {} -> {} takes effect at the next start", change.field,
                   change.before, change.after);
    } else if (change.field != "exhibit.scene") {
      spdlog::info("reload: {} {} -> {}", change.field, change.before, change.after);
    }
  }
  // A scene set at run time stays unless the file now names another one.
  if (next.scene != current.scene || !scene_set_at_run_time_) {
    scene_set_at_run_time_ = false;
    request_scene(next.scene, {});
  } else if (next.scene != shown_scene_) {
    spdlog::info("reload: exhibit.scene unchanged; keeping scene '{}' (set at run time)",
                 shown_scene_);
  }
  current.scene = next.scene;
  if (next.idle_timeout_s != current.idle_timeout_s) {
    current.idle_timeout_s = next.idle_timeout_s;
    server_.set_idle_timeout(std::chrono::seconds(current.idle_timeout_s));
  }
  if (next.schedule != current.schedule) {
    current.schedule = next.schedule;
    power_schedule_.set_hours(current.schedule,
                              std::chrono::floor<std::chrono::seconds>(options_.wall_clock()));
  }
  if (!(next.attract == current.attract)) {
    current.attract = next.attract;
    attract_.set_settings(current.attract, control::monotonic_ns());
  }
  // Also when unchanged: a bench run since the last read (hatchlight-bench.service) is taken up.
  current.auto_technique = next.auto_technique;
  choose_auto_technique(*exhibit_.renderer, current.auto_technique);
}

// A network update was validated and ordered by the room member; it is applied like a socket
// `set`. Its t_ns is the sender's clock (another machine), so latency counts from arrival.
void KioskLoop::service_room(const std::vector<pollfd>& fds) {
  for (control::Request& update : room_->service(fds)) {
    // Each kiosk keeps its own hours: a retained `power=off` would outlast its evening.
    if (std::erase_if(update.assignments,
                      [](const control::Assignment& a) { return a.key == "power"; }) &&
        !std::exchange(said_room_power_, true)) {
      spdlog::warn("mqtt: power from the room is ignored; each kiosk follows its own [schedule]");
    }
    control::Result<control::ChangeSet> changes = exhibit_.controls.apply(update.assignments);
    if (!changes) {
      spdlog::error("mqtt: update rejected: {}: {}; state unchanged", changes.error().field,
                    changes.error().message);
      continue;
    }
    exhibit_.renderer->invalidate(frame::passes_invalidated_by(changes.value()));
    if (changes.value().empty() && !update.scene) continue;
    if (attract_.drifting()) spdlog::info("attract mode: input, the light stops drifting");
    attract_.on_input(control::monotonic_ns());
    if (!changes.value().empty()) input_times_ns_.push_back(control::monotonic_ns());
    if (update.scene) {
      scene_set_at_run_time_ = true;
      request_scene(*update.scene, {"mqtt", {}, std::move(update.assignments)});
    }
  }
  const uint64_t now = control::monotonic_ns();
  if (room_->status_due(now)) room_->publish_status(status_fields(), now);
}

// Attract mode: nobody touched a control for a while, so the light drifts round.
void KioskLoop::drift_light() {
  const bool was_drifting = attract_.drifting();
  std::optional<double> azimuth = attract_.azimuth_at(
      control::monotonic_ns(), scene::resolve_light_controls(exhibit_.controls).azimuth_deg);
  if (!azimuth) return;
  if (!was_drifting) {
    spdlog::info("attract mode: idle for {} min, the light drifts at {} deg/s",
                 attract_.settings().idle_minutes, attract_.settings().azimuth_deg_per_s);
  }
  control::Result<control::ChangeSet> changes =
      exhibit_.controls.apply({{"light.azimuth", *azimuth}});
  if (changes) exhibit_.renderer->invalidate(frame::passes_invalidated_by(changes.value()));
}

#ifdef HATCHLIGHT_HAVE_MIXED
void KioskLoop::follow_mode() {
  if (frame::resolve_frame_settings(exhibit_.controls).mode != frame::FrameMode::Mixed) {
    plate_feed_.reset();
    plate_feed_failed_ = false;
    return;
  }
  if (plate_feed_ || plate_feed_failed_) return;
  const frame::Renderer& renderer = *exhibit_.renderer;
  try {
    plate_feed_.emplace(renderer.scene(), float(renderer.width_px()) / float(renderer.height_px()),
                        std::int64_t(control::monotonic_ns()));
  } catch (const std::runtime_error& error) {
    spdlog::error("mode=mixed: {}; showing the hatched scene", error.what());
    plate_feed_failed_ = true;
  }
}
#endif

int KioskLoop::run() {
  int signal_fd = open_signal_fd();
  if (signal_fd < 0) throw std::runtime_error("signalfd failed");
  spdlog::info("serving control socket {}", server_.path());
  service_.ready();
  std::vector<pollfd> fds;
  for (;;) {
    follow_power();
    // Closed: nothing is drawn, drifted or fed; the loop wakes for requests and the next change.
    const bool frame_due =
        display_on_ && exhibit_.renderer->has_stale_passes() && exhibit_.display->ready_for_frame();
    fds.clear();
    fds.push_back({signal_fd, POLLIN, 0});
    if (exhibit_.display->event_fd() >= 0) fds.push_back({exhibit_.display->event_fd(), POLLIN, 0});
    server_.append_poll_fds(fds);
    if (room_) room_->append_poll_fds(fds);
    if (scene_load_) fds.push_back({scene_load_->ready_fd(), POLLIN, 0});
#ifdef HATCHLIGHT_HAVE_MIXED
    if (display_on_) follow_mode();
    if (plate_feed_) plate_feed_->append_poll_fds(fds);
#endif
    // Idle: sleep until a request, a signal or the watchdog's next ping. Nothing changed =
    // nothing drawn.
    // A load whose worker still reads wakes the loop through its eventfd.
    const bool load_step_due = scene_load_ && !scene_load_->reading();
    int timeout_ms =
        (frame_due || !screenshots_.empty() || load_step_due) ? 0 : service_.poll_timeout_ms();
    // Each of these may want the loop awake sooner (-1: no wish).
    auto wake_within = [&timeout_ms](int ms) {
      if (ms >= 0 && (timeout_ms < 0 || ms < timeout_ms)) timeout_ms = ms;
    };
    const uint64_t now_ns = control::monotonic_ns();
    if (display_on_) wake_within(attract_.timeout_ms(now_ns));
    wake_within(power_timeout_ms(power_, options_.wall_clock()));
    wake_within(server_.poll_timeout_ms(now_ns));
    if (room_) wake_within(room_->poll_timeout_ms(now_ns));
#ifdef HATCHLIGHT_HAVE_MIXED
    if (plate_feed_ && plate_feed_->deadline_ns()) {
      wake_within(int(std::max<std::int64_t>(
          0, (*plate_feed_->deadline_ns() - std::int64_t(now_ns)) / 1'000'000 + 1)));
    }
#endif
    if (poll(fds.data(), fds.size(), timeout_ms) < 0 && errno != EINTR) {
      throw std::runtime_error("poll failed");
    }
    if (fds[0].revents & POLLIN) {
      signalfd_siginfo info{};
      (void)!read(signal_fd, &info, sizeof info);
      if (info.ssi_signo == SIGHUP) {
        service_.reloading();
        reload();
        service_.ready();
      } else {
        spdlog::info("signal {}: stopping", info.ssi_signo);
        service_.stopping();
        if (room_) room_->leave();
        close(signal_fd);
        return 0;
      }
    }
    if (exhibit_.display->event_fd() >= 0 && (fds[1].revents & POLLIN)) {
      exhibit_.display->handle_events();
    }
    server_.service(fds, *this);
    if (room_) service_room(fds);
#ifdef HATCHLIGHT_HAVE_MIXED
    if (plate_feed_)
      plate_feed_->service(fds, exhibit_.controls, *exhibit_.renderer,
                           std::int64_t(control::monotonic_ns()));
#endif
    if (display_on_) {
      drift_light();
      rotate_scene();
    }
    service_.ping_if_due();
    if (display_on_ && exhibit_.renderer->has_stale_passes() &&
        exhibit_.display->ready_for_frame()) {
      draw_frame();
    }
    if (!exhibit_.renderer->has_stale_passes()) answer_screenshots();
    advance_scene_load();
  }
}

}  // namespace hatchlight::app
