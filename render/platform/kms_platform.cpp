// The kiosk screen: DRM/KMS + GBM, no X or Wayland. Read top to bottom: list every card's
// connectors and modes and choose one ([display] connector and mode, platform/display_choice.h),
// find a CRTC and its primary plane, let the plane turn the picture when its `rotation`
// property lists the value (else the last pass turns it, platform/display_transform_pass.h),
// create the GBM surface and an EGL window on it, then present = draw, swap, lock the front
// buffer, flip. One page flip in flight at a time; vsync comes from the flip itself. Closed
// hours switch the screen off through the connector's DPMS property, or show one black frame
// without it.
#include <fcntl.h>
#include <gbm.h>
#include <unistd.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <glob.h>

#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "gl/read_pixels.h"
#include "platform/display_choice.h"
#include "platform/display_loss.h"
#include "platform/display_transform_pass.h"
#include "platform/egl_context.h"
#include "platform/offscreen_platforms.h"

namespace hatchlight::platform {
namespace {

// Where a listed connector is.
struct ConnectorPlace {
  std::string card;  // /dev/dri/cardN
  uint32_t connector_id = 0;
  std::vector<drmModeModeInfo> modes;
};

// Every connector of every card, as the pure choice sees them, and where each one is.
void list_connectors(std::vector<ConnectorInfo>& connectors, std::vector<ConnectorPlace>& places) {
  glob_t cards{};
  if (glob("/dev/dri/card*", 0, nullptr, &cards) != 0) return;
  for (size_t i = 0; i < cards.gl_pathc; ++i) {
    int fd = open(cards.gl_pathv[i], O_RDWR | O_CLOEXEC);
    if (fd < 0) continue;
    drmModeRes* resources = drmModeGetResources(fd);
    for (int c = 0; resources != nullptr && c < resources->count_connectors; ++c) {
      drmModeConnector* connector = drmModeGetConnector(fd, resources->connectors[c]);
      if (connector == nullptr) continue;
      ConnectorInfo info{connector_name(connector->connector_type, connector->connector_type_id),
                         connector->connection == DRM_MODE_CONNECTED,
                         {}};
      ConnectorPlace place{cards.gl_pathv[i], connector->connector_id, {}};
      for (int m = 0; m < connector->count_modes; ++m) {
        const drmModeModeInfo& mode = connector->modes[m];
        info.modes.push_back({mode.hdisplay, mode.vdisplay, int(mode.vrefresh),
                              (mode.flags & DRM_MODE_FLAG_INTERLACE) != 0,
                              (mode.type & DRM_MODE_TYPE_PREFERRED) != 0});
        place.modes.push_back(mode);
      }
      connectors.push_back(std::move(info));
      places.push_back(std::move(place));
      drmModeFreeConnector(connector);
    }
    if (resources != nullptr) drmModeFreeResources(resources);
    close(fd);
  }
  globfree(&cards);
}

// The CRTC of the connector's current encoder, else the first CRTC an encoder can drive; 0: none.
uint32_t find_crtc(int fd, const drmModeRes& resources, const drmModeConnector& connector) {
  uint32_t crtc_id = 0;
  if (drmModeEncoder* encoder =
          connector.encoder_id ? drmModeGetEncoder(fd, connector.encoder_id) : nullptr) {
    crtc_id = encoder->crtc_id;
    drmModeFreeEncoder(encoder);
  }
  for (int e = 0; crtc_id == 0 && e < connector.count_encoders; ++e) {
    drmModeEncoder* candidate = drmModeGetEncoder(fd, connector.encoders[e]);
    if (candidate == nullptr) continue;
    for (int k = 0; k < resources.count_crtcs; ++k) {
      if (candidate->possible_crtcs & (1u << k)) {
        crtc_id = resources.crtcs[k];
        break;
      }
    }
    drmModeFreeEncoder(candidate);
  }
  return crtc_id;
}

// The CRTC's primary plane and its `rotation` property; supported is the OR of 1 << each value
// the property lists (0: the driver offers none).
struct PlaneRotation {
  uint32_t plane_id = 0;
  uint32_t property_id = 0;
  uint64_t supported = 0;
  uint64_t current = 0;
};

PlaneRotation primary_plane_rotation(int fd, const drmModeRes& resources, uint32_t crtc_id) {
  PlaneRotation found;
  drmSetClientCap(fd, DRM_CLIENT_CAP_UNIVERSAL_PLANES, 1);  // primary planes are listed too
  int crtc_index = 0;
  while (crtc_index < resources.count_crtcs && resources.crtcs[crtc_index] != crtc_id) ++crtc_index;
  drmModePlaneRes* planes = drmModeGetPlaneResources(fd);
  for (uint32_t p = 0; planes != nullptr && p < planes->count_planes && !found.plane_id; ++p) {
    drmModePlane* plane = drmModeGetPlane(fd, planes->planes[p]);
    if (plane == nullptr) continue;
    const bool on_crtc = (plane->possible_crtcs & (1u << crtc_index)) != 0;
    drmModeFreePlane(plane);
    if (!on_crtc) continue;
    drmModeObjectProperties* properties =
        drmModeObjectGetProperties(fd, planes->planes[p], DRM_MODE_OBJECT_PLANE);
    bool primary = false;
    PlaneRotation rotation{planes->planes[p], 0, 0, 0};
    for (uint32_t i = 0; properties != nullptr && i < properties->count_props; ++i) {
      drmModePropertyRes* property = drmModeGetProperty(fd, properties->props[i]);
      if (property == nullptr) continue;
      if (std::strcmp(property->name, "type") == 0) {
        primary = properties->prop_values[i] == DRM_PLANE_TYPE_PRIMARY;
      } else if (std::strcmp(property->name, "rotation") == 0 &&
                 drm_property_type_is(property, DRM_MODE_PROP_BITMASK)) {
        rotation.property_id = property->prop_id;
        rotation.current = properties->prop_values[i];
        for (int e = 0; e < property->count_enums; ++e) {
          rotation.supported |= uint64_t(1) << property->enums[e].value;
        }
      }
      drmModeFreeProperty(property);
    }
    if (properties != nullptr) drmModeFreeObjectProperties(properties);
    if (primary) found = rotation;
  }
  if (planes != nullptr) drmModeFreePlaneResources(planes);
  return found;
}

struct KmsOutput {
  int fd = -1;
  std::string connector_name;
  uint32_t connector_id = 0;
  uint32_t crtc_id = 0;
  drmModeModeInfo mode{};
  std::string mode_name;
  bool plane_turns = false;  // the plane's rotation property shows the transform
};

// Opens the chosen connector's card, finds its CRTC and sets the plane's rotation: the
// transform's value when the plane lists it (platform::plane_rotation_value), else rotate-0 (a
// previous run may have left it turned) and the last pass turns.
KmsOutput open_output(const ConnectorInfo& chosen, const ConnectorPlace& place, size_t mode,
                      const DisplayTransform& transform) {
  KmsOutput out{-1,   chosen.name,       place.connector_id,
                0,    place.modes[mode], platform::mode_name(chosen.modes[mode]),
                false};
  out.fd = open(place.card.c_str(), O_RDWR | O_CLOEXEC);
  if (out.fd < 0) throw PlatformError("kms: " + place.card + ": " + std::strerror(errno));
  drmModeRes* resources = drmModeGetResources(out.fd);
  drmModeConnector* connector = drmModeGetConnector(out.fd, place.connector_id);
  if (resources != nullptr && connector != nullptr) {
    out.crtc_id = find_crtc(out.fd, *resources, *connector);
  }
  PlaneRotation plane;
  if (out.crtc_id != 0) plane = primary_plane_rotation(out.fd, *resources, out.crtc_id);
  if (connector != nullptr) drmModeFreeConnector(connector);
  if (resources != nullptr) drmModeFreeResources(resources);
  if (out.crtc_id == 0) {
    close(out.fd);
    throw PlatformError("kms: no CRTC can drive " + chosen.name);
  }
  const std::optional<uint64_t> value = plane_rotation_value(transform, plane.supported);
  if (plane.property_id != 0) {
    const uint64_t wanted = value.value_or(kDrmRotate0);
    bool set = wanted == plane.current;
    if (!set) {
      // The plane may still show the console's framebuffer, which a quarter turn would not fit:
      // the CRTC goes off first, and the first present sets the mode again.
      drmModeSetCrtc(out.fd, out.crtc_id, 0, 0, 0, nullptr, 0, nullptr);
      set = drmModeObjectSetProperty(out.fd, plane.plane_id, DRM_MODE_OBJECT_PLANE,
                                     plane.property_id, wanted) == 0;
      if (!set) {
        spdlog::warn("kms: the plane's rotation property refused {:#x} ({}){}", wanted,
                     std::strerror(errno), value ? "; turning in the last pass" : "");
      }
    }
    out.plane_turns = value.has_value() && set;
  }
  return out;
}

// The connector's "DPMS" property, or 0 when the driver has none.
uint32_t find_dpms_property(int fd, uint32_t connector_id) {
  drmModeObjectProperties* properties =
      drmModeObjectGetProperties(fd, connector_id, DRM_MODE_OBJECT_CONNECTOR);
  uint32_t id = 0;
  for (uint32_t i = 0; properties != nullptr && i < properties->count_props && id == 0; ++i) {
    drmModePropertyRes* property = drmModeGetProperty(fd, properties->props[i]);
    if (property != nullptr && std::strcmp(property->name, "DPMS") == 0) id = property->prop_id;
    drmModeFreeProperty(property);
  }
  drmModeFreeObjectProperties(properties);
  return id;
}

class KmsPlatform final : public DisplayPlatform {
 public:
  KmsPlatform(KmsOutput output, const DisplayTransform& transform)
      : output_(std::move(output)),
        transform_(transform),
        // The plane scans a framebuffer of the picture's size; the last pass draws the mode's.
        surface_size_(output_.plane_turns ? platform::picture_size(mode_size(), transform_)
                                          : mode_size()),
        gbm_(gbm_create_device(output_.fd)),
        surface_(gbm_surface_create(gbm_, uint32_t(surface_size_.width_px),
                                    uint32_t(surface_size_.height_px), GBM_FORMAT_XRGB8888,
                                    GBM_BO_USE_SCANOUT | GBM_BO_USE_RENDERING)),
        egl_(get_platform_display(EGL_PLATFORM_GBM_KHR, gbm_), EGL_WINDOW_BIT,
             GBM_FORMAT_XRGB8888) {
    if (surface_ == nullptr) throw PlatformError("gbm_surface_create failed");
    egl_surface_ = eglCreateWindowSurface(egl_.display(), egl_.config(),
                                          reinterpret_cast<EGLNativeWindowType>(surface_), nullptr);
    if (egl_surface_ == EGL_NO_SURFACE) throw PlatformError("eglCreateWindowSurface failed");
    egl_.make_current(egl_surface_);
    eglSwapInterval(egl_.display(), 1);
    if (!output_.plane_turns && !transform_.identity()) pass_.emplace(transform_, mode_size());
    dpms_property_ = find_dpms_property(output_.fd, output_.connector_id);
    spdlog::info("kms: connector {}, mode {}, rotation {}, mirror {}{}", output_.connector_name,
                 output_.mode_name, transform_.rotation_deg, mirror_name(transform_.mirror),
                 transform_.identity() ? ""
                 : output_.plane_turns ? " (by the plane's rotation property)"
                                       : " (in the last pass)");
  }

  ~KmsPlatform() override {
    if (pending_bo_ != nullptr) gbm_surface_release_buffer(surface_, pending_bo_);
    if (shown_bo_ != nullptr) gbm_surface_release_buffer(surface_, shown_bo_);
    pass_.reset();
    eglDestroySurface(egl_.display(), egl_surface_);
    gbm_surface_destroy(surface_);
    gbm_device_destroy(gbm_);
    close(output_.fd);
  }

  std::string_view name() const override { return "kms"; }
  int width_px() const override { return output_.mode.hdisplay; }
  int height_px() const override { return output_.mode.vdisplay; }
  PixelSize picture_size() const override {
    return output_.plane_turns ? surface_size_ : platform::picture_size(mode_size(), transform_);
  }
  std::string connector_name() const override { return output_.connector_name; }
  std::string mode_name() const override { return output_.mode_name; }
  const DisplayTransform& transform() const override { return transform_; }
  int event_fd() const override { return output_.fd; }
  bool ready_for_frame() const override { return pending_bo_ == nullptr; }

  void present(const Picture& picture) override {
    if (pass_) {
      pass_->draw(picture.texture, 0);
    } else {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, picture.framebuffer);
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      glBlitFramebuffer(0, 0, surface_size_.width_px, surface_size_.height_px, 0, 0,
                        surface_size_.width_px, surface_size_.height_px, GL_COLOR_BUFFER_BIT,
                        GL_NEAREST);
    }
    show_back_buffer();
  }

  void set_power(bool on) override {
    if (dpms_property_ != 0) {
      if (drmModeConnectorSetProperty(output_.fd, output_.connector_id, dpms_property_,
                                      on ? DRM_MODE_DPMS_ON : DRM_MODE_DPMS_OFF) == 0) {
        return;
      }
      spdlog::warn("kms: DPMS {} on connector {} failed: {}", on ? "on" : "off",
                   output_.connector_name, std::strerror(errno));
    }
    if (on) return;  // the kiosk loop's next frame shows the current state
    // No DPMS: the screen stays lit, but black.
    GLfloat clear[4];
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glClearColor(clear[0], clear[1], clear[2], clear[3]);
    show_back_buffer();
  }

  // The window's buffers are the driver's after a swap: the picture is read and turned here.
  std::vector<std::uint8_t> read_shown_rgba(const Picture& picture) const override {
    const PixelSize size = picture_size();
    return turn_rgba(gl::read_rgba<std::uint8_t>(picture.framebuffer, size.width_px, size.height_px,
                                                 GL_RGBA, GL_UNSIGNED_BYTE),
                     size, transform_);
  }

  void handle_events() override {
    drmEventContext context{};
    context.version = 2;
    context.page_flip_handler = [](int, unsigned, unsigned, unsigned, void* self) {
      static_cast<KmsPlatform*>(self)->flip_done();
    };
    drmHandleEvent(output_.fd, &context);
  }

 private:
  // Swaps the EGL window's back buffer onto the screen: the first time by a mode set, then by
  // page flips (ready_for_frame() must be true).
  void show_back_buffer() {
    check_presented(name(), eglSwapBuffers(egl_.display(), egl_surface_) == EGL_TRUE);
    gbm_bo* bo = gbm_surface_lock_front_buffer(surface_);
    uint32_t fb_id = framebuffer_for(bo);
    if (!mode_set_) {
      if (drmModeSetCrtc(output_.fd, output_.crtc_id, fb_id, 0, 0, &output_.connector_id, 1,
                         &output_.mode) != 0) {
        throw PlatformError(std::string("drmModeSetCrtc failed: ") + std::strerror(errno));
      }
      mode_set_ = true;
      shown_bo_ = bo;
      return;
    }
    if (drmModePageFlip(output_.fd, output_.crtc_id, fb_id, DRM_MODE_PAGE_FLIP_EVENT, this) != 0) {
      // The display went away (unplugged) or the mode was lost: let systemd restart us.
      throw DisplayLost(std::string("drmModePageFlip failed: ") + std::strerror(errno));
    }
    pending_bo_ = bo;
  }

  PixelSize mode_size() const { return {output_.mode.hdisplay, output_.mode.vdisplay}; }

  void flip_done() {
    if (shown_bo_ != nullptr) gbm_surface_release_buffer(surface_, shown_bo_);
    shown_bo_ = pending_bo_;
    pending_bo_ = nullptr;
  }

  // One DRM framebuffer per GBM buffer, made on first sight and kept as its user data.
  uint32_t framebuffer_for(gbm_bo* bo) {
    if (void* cached = gbm_bo_get_user_data(bo)) {
      return static_cast<uint32_t>(reinterpret_cast<uintptr_t>(cached));
    }
    uint32_t fb_id = 0;
    uint32_t handle = gbm_bo_get_handle(bo).u32;
    uint32_t stride = gbm_bo_get_stride(bo);
    if (drmModeAddFB(output_.fd, gbm_bo_get_width(bo), gbm_bo_get_height(bo), 24, 32, stride,
                     handle, &fb_id) != 0) {
      throw PlatformError(std::string("drmModeAddFB failed: ") + std::strerror(errno));
    }
    // GBM keeps a surface's few buffers for its lifetime; their framebuffers go with the fd.
    gbm_bo_set_user_data(bo, reinterpret_cast<void*>(static_cast<uintptr_t>(fb_id)), nullptr);
    return fb_id;
  }

  KmsOutput output_;
  DisplayTransform transform_;
  PixelSize surface_size_;
  gbm_device* gbm_;
  gbm_surface* surface_;
  EglContext egl_;
  EGLSurface egl_surface_ = EGL_NO_SURFACE;
  std::optional<DisplayTransformPass> pass_;  // the last pass's turn, when the plane's is not
  gbm_bo* shown_bo_ = nullptr;
  gbm_bo* pending_bo_ = nullptr;
  bool mode_set_ = false;
  uint32_t dpms_property_ = 0;  // 0: none; off is a black frame
};

}  // namespace

bool kms_display_connected() {
  std::vector<ConnectorInfo> connectors;
  std::vector<ConnectorPlace> places;
  list_connectors(connectors, places);
  for (const ConnectorInfo& connector : connectors) {
    if (connector.connected && !connector.modes.empty()) return true;
  }
  return false;
}

std::unique_ptr<DisplayPlatform> open_kms_platform(const DisplaySettings& settings) {
  std::vector<ConnectorInfo> connectors;
  std::vector<ConnectorPlace> places;
  list_connectors(connectors, places);
  const DisplayChoice choice = choose_display(connectors, settings.connector, settings.mode);
  return std::make_unique<KmsPlatform>(
      open_output(connectors[choice.connector], places[choice.connector], choice.mode,
                  settings.transform),
      settings.transform);
}

}  // namespace hatchlight::platform
