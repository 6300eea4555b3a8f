// The kiosk screen: DRM/KMS + GBM, no X or Wayland. Read top to bottom: open the card,
// pick the connected connector and its preferred mode, find a CRTC, create the GBM
// surface and an EGL window on it, then present = swap, lock the front buffer, flip.
// One page flip in flight at a time; vsync comes from the flip itself. Closed hours switch
// the screen off through the connector's DPMS property, or show one black frame without it.
#include <fcntl.h>
#include <gbm.h>
#include <unistd.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <glob.h>

#include <cstring>
#include <string>

#include <spdlog/spdlog.h>

#include "platform/display_loss.h"
#include "platform/egl_context.h"
#include "platform/offscreen_platforms.h"

namespace hatchlight::platform {
namespace {

struct KmsOutput {
  int fd = -1;
  uint32_t connector_id = 0;
  uint32_t crtc_id = 0;
  drmModeModeInfo mode{};
};

// Finds the first card with a connected connector; fills `out` and returns true.
bool find_connected_output(KmsOutput& out) {
  glob_t cards{};
  if (glob("/dev/dri/card*", 0, nullptr, &cards) != 0) return false;
  bool found = false;
  for (size_t i = 0; i < cards.gl_pathc && !found; ++i) {
    int fd = open(cards.gl_pathv[i], O_RDWR | O_CLOEXEC);
    if (fd < 0) continue;
    drmModeRes* resources = drmModeGetResources(fd);
    for (int c = 0; resources != nullptr && c < resources->count_connectors && !found; ++c) {
      drmModeConnector* connector = drmModeGetConnector(fd, resources->connectors[c]);
      if (connector == nullptr) continue;
      if (connector->connection == DRM_MODE_CONNECTED && connector->count_modes > 0) {
        out.mode = connector->modes[0];
        for (int m = 0; m < connector->count_modes; ++m) {
          if (connector->modes[m].type & DRM_MODE_TYPE_PREFERRED) out.mode = connector->modes[m];
        }
        // The CRTC of the current encoder, else the first CRTC an encoder can drive.
        drmModeEncoder* encoder =
            connector->encoder_id ? drmModeGetEncoder(fd, connector->encoder_id) : nullptr;
        if (encoder != nullptr && encoder->crtc_id != 0) out.crtc_id = encoder->crtc_id;
        if (encoder != nullptr) drmModeFreeEncoder(encoder);
        for (int e = 0; out.crtc_id == 0 && e < connector->count_encoders; ++e) {
          drmModeEncoder* candidate = drmModeGetEncoder(fd, connector->encoders[e]);
          if (candidate == nullptr) continue;
          for (int k = 0; k < resources->count_crtcs; ++k) {
            if (candidate->possible_crtcs & (1u << k)) {
              out.crtc_id = resources->crtcs[k];
              break;
            }
          }
          drmModeFreeEncoder(candidate);
        }
        if (out.crtc_id != 0) {
          out.connector_id = connector->connector_id;
          out.fd = fd;
          found = true;
        }
      }
      drmModeFreeConnector(connector);
    }
    if (resources != nullptr) drmModeFreeResources(resources);
    if (!found) close(fd);
  }
  globfree(&cards);
  return found;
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
  explicit KmsPlatform(KmsOutput output)
      : output_(output),
        gbm_(gbm_create_device(output_.fd)),
        surface_(gbm_surface_create(gbm_, output_.mode.hdisplay, output_.mode.vdisplay,
                                    GBM_FORMAT_XRGB8888,
                                    GBM_BO_USE_SCANOUT | GBM_BO_USE_RENDERING)),
        egl_(get_platform_display(EGL_PLATFORM_GBM_KHR, gbm_), EGL_WINDOW_BIT,
             GBM_FORMAT_XRGB8888) {
    if (surface_ == nullptr) throw PlatformError("gbm_surface_create failed");
    egl_surface_ = eglCreateWindowSurface(egl_.display(), egl_.config(),
                                          reinterpret_cast<EGLNativeWindowType>(surface_), nullptr);
    if (egl_surface_ == EGL_NO_SURFACE) throw PlatformError("eglCreateWindowSurface failed");
    egl_.make_current(egl_surface_);
    eglSwapInterval(egl_.display(), 1);
    dpms_property_ = find_dpms_property(output_.fd, output_.connector_id);
    spdlog::info("kms: {}x{}@{} on connector {}", output_.mode.hdisplay, output_.mode.vdisplay,
                 output_.mode.vrefresh, output_.connector_id);
  }

  ~KmsPlatform() override {
    if (pending_bo_ != nullptr) gbm_surface_release_buffer(surface_, pending_bo_);
    if (shown_bo_ != nullptr) gbm_surface_release_buffer(surface_, shown_bo_);
    eglDestroySurface(egl_.display(), egl_surface_);
    gbm_surface_destroy(surface_);
    gbm_device_destroy(gbm_);
    close(output_.fd);
  }

  std::string_view name() const override { return "kms"; }
  int width_px() const override { return output_.mode.hdisplay; }
  int height_px() const override { return output_.mode.vdisplay; }
  int event_fd() const override { return output_.fd; }
  bool ready_for_frame() const override { return pending_bo_ == nullptr; }

  void present(GLuint source_framebuffer) override {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, source_framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, width_px(), height_px(), 0, 0, width_px(), height_px(),
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    show_back_buffer();
  }

  void set_power(bool on) override {
    if (dpms_property_ != 0) {
      if (drmModeConnectorSetProperty(output_.fd, output_.connector_id, dpms_property_,
                                      on ? DRM_MODE_DPMS_ON : DRM_MODE_DPMS_OFF) == 0) {
        return;
      }
      spdlog::warn("kms: DPMS {} on connector {} failed: {}", on ? "on" : "off",
                   output_.connector_id, std::strerror(errno));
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
  gbm_device* gbm_;
  gbm_surface* surface_;
  EglContext egl_;
  EGLSurface egl_surface_ = EGL_NO_SURFACE;
  gbm_bo* shown_bo_ = nullptr;
  gbm_bo* pending_bo_ = nullptr;
  bool mode_set_ = false;
  uint32_t dpms_property_ = 0;  // 0: none; off is a black frame
};

}  // namespace

bool kms_display_connected() {
  KmsOutput output;
  if (!find_connected_output(output)) return false;
  close(output.fd);
  return true;
}

std::unique_ptr<DisplayPlatform> open_kms_platform() {
  KmsOutput output;
  if (!find_connected_output(output)) throw PlatformError("kms: no connected display found");
  return std::make_unique<KmsPlatform>(output);
}

}  // namespace hatchlight::platform
