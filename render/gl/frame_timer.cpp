#include "gl/frame_timer.h"

#include <EGL/egl.h>

#include "control/util/monotonic_clock.h"
#include "gl/extensions.h"

namespace hatchlight::gl {
namespace {

struct TimerQueryApi {
  PFNGLGENQUERIESEXTPROC gen = nullptr;
  PFNGLDELETEQUERIESEXTPROC remove = nullptr;
  PFNGLBEGINQUERYEXTPROC begin = nullptr;
  PFNGLENDQUERYEXTPROC end = nullptr;
  PFNGLGETQUERYOBJECTUI64VEXTPROC result = nullptr;
};

// Loaded once per process: entry points are the same for every context of one driver.
const TimerQueryApi& timer_query_api() {
  static const TimerQueryApi api = [] {
    TimerQueryApi loaded;
    if (!has_extension(reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS)),
                       "GL_EXT_disjoint_timer_query")) {
      return loaded;
    }
    loaded.gen = reinterpret_cast<PFNGLGENQUERIESEXTPROC>(eglGetProcAddress("glGenQueriesEXT"));
    loaded.remove =
        reinterpret_cast<PFNGLDELETEQUERIESEXTPROC>(eglGetProcAddress("glDeleteQueriesEXT"));
    loaded.begin = reinterpret_cast<PFNGLBEGINQUERYEXTPROC>(eglGetProcAddress("glBeginQueryEXT"));
    loaded.end = reinterpret_cast<PFNGLENDQUERYEXTPROC>(eglGetProcAddress("glEndQueryEXT"));
    loaded.result = reinterpret_cast<PFNGLGETQUERYOBJECTUI64VEXTPROC>(
        eglGetProcAddress("glGetQueryObjectui64vEXT"));
    if (!loaded.gen || !loaded.remove || !loaded.begin || !loaded.end || !loaded.result)
      return TimerQueryApi{};
    return loaded;
  }();
  return api;
}

}  // namespace

FrameTimer::FrameTimer() {
  if (timer_query_api().gen != nullptr) timer_query_api().gen(1, &query_);
}

FrameTimer::~FrameTimer() {
  if (query_ != 0) timer_query_api().remove(1, &query_);
}

void FrameTimer::begin() {
  if (query_ != 0) {
    GLint disjoint = 0;  // reading the flag clears it: only a disjoint inside this frame counts
    glGetIntegerv(GL_GPU_DISJOINT_EXT, &disjoint);
    timer_query_api().begin(GL_TIME_ELAPSED_EXT, query_);
  }
  start_ns_ = control::monotonic_ns();
}

FrameTimer::Lap FrameTimer::end() {
  if (query_ != 0) timer_query_api().end(GL_TIME_ELAPSED_EXT);
  glFinish();
  const double wall_ms = double(control::monotonic_ns() - start_ns_) / 1e6;
  if (query_ == 0) return {wall_ms, wall_ms};
  GLuint64 elapsed_ns = 0;
  timer_query_api().result(query_, GL_QUERY_RESULT_EXT, &elapsed_ns);
  GLint disjoint = 0;
  glGetIntegerv(GL_GPU_DISJOINT_EXT, &disjoint);
  return {disjoint ? wall_ms : double(elapsed_ns) / 1e6, wall_ms};
}

}  // namespace hatchlight::gl
