// Soak: the default exhibit rendered for 20,000 frames at 160x90 with random control churn
// (light, technique, shadow map size, taps, style, outlines). After a warm-up the process's
// resident memory must stay within 5 MB, the number of live GL objects must not change, and no
// frame may leave a GL error.
//
// Resident memory is compared like with like: each reading is taken in the same control
// state, with every technique's shadow maps (2D and cube) brought to one size, after glFinish
// and malloc_trim, and the medians of three readings at either end are compared. Otherwise
// the reading depends on which map sizes the churn left each technique with (a 512² cube map
// is 6 MB, a 256² one 1.5 MB: texture memory is host memory on llvmpipe) and on the
// allocator's high-water mark, not on leaks. The test runs llvmpipe on one thread
// (LP_NUM_THREADS=0, tests/soak/CMakeLists.txt): its rasterizer threads' pools wander by
// ±10 MB. Measured so: readings from frame 5,000 to 20,000 within 0.4 MB. A leak still shows:
// 13,000 frames between the medians leaking 400 bytes each is 5 MB.
#include <gtest/gtest.h>

#include <cstdio>
#include <malloc.h>
#include <algorithm>
#include <iterator>
#include <random>
#include <string>
#include <unistd.h>

#include "render_test_support.h"
#include "scene/scene_controls.h"

namespace hatchlight::testing {
namespace {

constexpr int kFrames = 20000;
// Long enough for the allocator and llvmpipe's caches to settle (measured: most of the
// residual growth is in the first few thousand frames).
constexpr int kWarmUpFrames = 5000;
constexpr int kCheckEvery = 1000;

long resident_kb() {
  long pages_total = 0, pages_resident = 0;
  FILE* statm = std::fopen("/proc/self/statm", "r");
  if (statm == nullptr) return -1;
  int read = std::fscanf(statm, "%ld %ld", &pages_total, &pages_resident);
  std::fclose(statm);
  return read == 2 ? pages_resident * (sysconf(_SC_PAGESIZE) / 1024) : -1;
}

// Live GL names of each kind, counted by asking the driver about every name up to a bound
// (drivers hand out small consecutive names; the bound is far above what the renderer uses).
struct GlObjectCount {
  int textures = 0, buffers = 0, framebuffers = 0, renderbuffers = 0, programs = 0, shaders = 0,
      vertex_arrays = 0, samplers = 0;
  bool operator==(const GlObjectCount&) const = default;
};

GlObjectCount count_gl_objects() {
  constexpr GLuint kMaxName = 4096;
  GlObjectCount n;
  for (GLuint name = 1; name <= kMaxName; ++name) {
    n.textures += glIsTexture(name) == GL_TRUE;
    n.buffers += glIsBuffer(name) == GL_TRUE;
    n.framebuffers += glIsFramebuffer(name) == GL_TRUE;
    n.renderbuffers += glIsRenderbuffer(name) == GL_TRUE;
    n.programs += glIsProgram(name) == GL_TRUE;
    n.shaders += glIsShader(name) == GL_TRUE;
    n.vertex_arrays += glIsVertexArray(name) == GL_TRUE;
    n.samplers += glIsSampler(name) == GL_TRUE;
  }
  return n;
}

std::string describe(const GlObjectCount& n) {
  return "textures=" + std::to_string(n.textures) + " buffers=" + std::to_string(n.buffers) +
         " framebuffers=" + std::to_string(n.framebuffers) +
         " renderbuffers=" + std::to_string(n.renderbuffers) +
         " programs=" + std::to_string(n.programs) + " shaders=" + std::to_string(n.shaders) +
         " vertex_arrays=" + std::to_string(n.vertex_arrays) +
         " samplers=" + std::to_string(n.samplers);
}

const char* const kTechniques[] = {"planar", "volume", "map", "pcf", "pcss", "area", "auto"};
// The tap counts the churn picks from: a ladder over pcf.taps' range (1 to 64). Each count is
// a program per technique and map kind (shadow_map_technique.h); all 64 are 281 programs,
// whose llvmpipe variants hold 300 MB and, evicted and rebuilt by the driver, let resident
// memory creep by 2.3 MB over the run (measured) whatever our code does.
constexpr int kTapLadder[] = {1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64};

// One random absolute change, like a visitor on the knobs and buttons.
std::vector<std::string> random_change(std::mt19937& rng) {
  static const int map_sizes[] = {256, 512};
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  switch (pick(10)) {
    case 0:
      return {std::string("technique=") + kTechniques[pick(7)]};
    case 1:
      return {"shadow.map_size=" + std::to_string(map_sizes[pick(2)])};
    case 2:
      return {"pcf.taps=" + std::to_string(kTapLadder[pick(std::size(kTapLadder))])};
    case 3:
      return {"light.distance=" + std::to_string(uniform(0.5, 20.0))};
    case 4:
      return {pick(2) ? "style=ink" : "style=copper"};
    case 5:
      return {"outline.width_px=" + std::to_string(uniform(0.0, 8.0))};
    default:
      return {"light.azimuth=" + std::to_string(uniform(0.0, 359.9)),
              "light.elevation=" + std::to_string(uniform(5.0, 85.0))};
  }
}

TEST(Soak, TwentyThousandFramesOfChurnLeakNothing) {
  app::Exhibit exhibit = open_test_exhibit("default", 160, 90);
  frame::Renderer& renderer = *exhibit.renderer;
  auto apply = [&](const std::vector<std::string>& tokens) {
    control::ChangeSet changes = scene::apply_tokens(exhibit.controls, tokens, "soak");
    renderer.invalidate(frame::passes_invalidated_by(changes));
    return renderer.render(exhibit.controls).shading;
  };
  auto settled_resident_kb = [&] {
    // Each technique keeps its maps (2D and cube) at the size it last drew them: bring them
    // all to one size, with and without a cube map, before the one state measured.
    for (const char* distance : {"light.distance=0.6", "light.distance=6"}) {
      for (const char* technique : kTechniques) {
        apply({std::string("technique=") + technique, "shadow.map_size=512", distance});
      }
    }
    apply({"technique=pcf", "shadow.map_size=512", "pcf.taps=8", "style=ink",
           "outline.width_px=1.5", "light.azimuth=30", "light.elevation=55", "light.distance=6"});
    glFinish();
    malloc_trim(0);
    return resident_kb();
  };
  // Every program (techniques keep one per tap count), and every pipeline state llvmpipe
  // compiles a variant for, is built once first: each technique with both map kinds (a light
  // among the casters, 0.6 m from the orbit centre, gets a cube map) and every tap count of the
  // ladder, then with both styles and outlines on and off. Afterwards any growth is a leak.
  renderer.warm_up_techniques(exhibit.controls);
  for (const char* distance : {"light.distance=0.6", "light.distance=12"}) {
    for (const char* technique : kTechniques) {
      for (int taps : kTapLadder) {
        apply(
            {std::string("technique=") + technique, "pcf.taps=" + std::to_string(taps), distance});
      }
      for (const char* style : {"style=ink", "style=copper"}) {
        for (const char* outline : {"outline.width_px=0", "outline.width_px=2"}) {
          apply({std::string("technique=") + technique, style, outline, distance});
        }
      }
    }
  }
  std::mt19937 rng(20261213);
  std::vector<long> settled_kb;  // one reading per checkpoint, the first at the end of warm-up
  GlObjectCount warm_objects;
  int frames = 0;
  for (int changes = 0; frames < kFrames; ++changes) {
    ASSERT_LT(changes, 2 * kFrames) << "most changes should redraw";
    if (!apply(random_change(rng))) continue;
    ++frames;
    GLenum error = glGetError();
    ASSERT_EQ(error, GLenum(GL_NO_ERROR))
        << "GL error 0x" << std::hex << error << " at frame " << std::dec << frames;
    if (frames < kWarmUpFrames || frames % kCheckEvery != 0) continue;
    settled_kb.push_back(settled_resident_kb());
    std::printf("frame %d: settled rss=%ld kB (heap in use %zu kB)\n", frames, settled_kb.back(),
                mallinfo2().uordblks / 1024);
    if (frames == kWarmUpFrames) {
      warm_objects = count_gl_objects();
      std::printf("after warm-up: %s\n", describe(warm_objects).c_str());
    } else {
      GlObjectCount objects = count_gl_objects();
      ASSERT_EQ(objects, warm_objects) << "frame " << frames << ": " << describe(objects)
                                       << " (after warm-up: " << describe(warm_objects) << ")";
    }
  }
  // Compare the median of the first three readings with that of the last three, so that one
  // odd reading (whatever the driver holds at that moment) decides nothing.
  ASSERT_GE(settled_kb.size(), 6u);
  auto median_of_three = [](long a, long b, long c) {
    return std::max(std::min(a, b), std::min(std::max(a, b), c));
  };
  const size_t n = settled_kb.size();
  const long warm_kb = median_of_three(settled_kb[0], settled_kb[1], settled_kb[2]);
  const long final_kb = median_of_three(settled_kb[n - 3], settled_kb[n - 2], settled_kb[n - 1]);
  std::printf("frames=%d rss after warm-up=%ld kB final=%ld kB growth=%ld kB (medians of three)\n",
              frames, warm_kb, final_kb, final_kb - warm_kb);
  EXPECT_LT(final_kb - warm_kb, 5 * 1024) << "resident memory grew after warm-up";
}

}  // namespace
}  // namespace hatchlight::testing
