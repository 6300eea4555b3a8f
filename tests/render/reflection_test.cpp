// Planar mirrors (issue 19) on llvmpipe at 320x180: where a reflection lands against the mirrored
// geometry projected on the CPU, what must not show in it, and that scenes without mirrors and
// cameras below them draw exactly what they drew before.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>

#include "gl/gl.h"
#include "reference/reflection_image.h"
#include "reference/scene_view.h"
#include "render_test_support.h"
#include "scene/mirror_planes.h"
#include "scene/procedural.h"

namespace hatchlight::testing {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 180;

std::string write_mirror_scene(const std::string& name, const std::string& objects,
                               const std::string& eye = "[0.0, 3.0, 6.0]") {
  const std::string path =
      (std::filesystem::temp_directory_path() /
       ("hatchlight_mirror_" + name + "_" + std::to_string(getpid()) + ".toml"))
          .string();
  std::ofstream(path) << "[camera]\neye_m = " << eye
                      << "\ntarget_m = [0.0, 0.4, 0.0]\nfov_y_deg = 45.0\n"
                         "[controls]\n\"light.azimuth\" = 40.0\n\"light.elevation\" = 50.0\n"
                         "\"light.distance\" = 5.0\n\"technique\" = \"pcf\"\n"
                      << objects;
  return path;
}

const std::string kBall =
    "[[object]]\nname = \"ball\"\nmesh = \"sphere\"\nradius_m = 0.5\nsegments_around = 64\n"
    "rings = 32\ntranslate_m = [0.0, 1.0, 0.0]\n";
std::string floor_with(const std::string& reflect_line) {
  return "[[object]]\nname = \"floor\"\nmesh = \"plane\"\nsize_x_m = 8.0\nsize_z_m = 8.0\n" +
         reflect_line;
}

// The first frame of a scene, from an exhibit of its own (which leaves its context current).
std::vector<uint8_t> rendered_rgba(const std::string& path) {
  app::Exhibit exhibit = open_test_exhibit(path, kWidth, kHeight);
  exhibit.renderer->render(exhibit.controls);
  return exhibit.renderer->read_output_rgba();
}

struct Bounds {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  double cx = 0.0, cy = 0.0;
  size_t count = 0;
};

Bounds bounds_of(const std::vector<bool>& set) {
  Bounds b;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (!set[size_t(y) * kWidth + size_t(x)]) continue;
      b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y);
      b.x1 = std::max(b.x1, x), b.y1 = std::max(b.y1, y);
      b.cx += x, b.cy += y, ++b.count;
    }
  }
  if (b.count > 0) b.cx /= double(b.count), b.cy /= double(b.count);
  return b;
}

// The pixels the mesh (through `model`) covers on screen that show the object `mirror_id`.
std::vector<bool> predicted(const scene::Mesh& mesh, const glm::mat4& model,
                            const frame::Renderer& renderer, int mirror_id) {
  const scene::Camera& camera = renderer.scene().camera;
  const glm::mat4 view_projection =
      camera.projection(float(kWidth) / float(kHeight)) * camera.view();
  Mask mask{kWidth, kHeight, std::vector<unsigned char>(size_t(kWidth) * kHeight, 0)};
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    glm::vec2 w[3];
    bool in_front = true;
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 p(model * glm::vec4(mesh.vertices[mesh.indices[t + k]].position_m, 1.0f));
      in_front = in_front && to_window(view_projection, p, kWidth, kHeight, w[k]);
    }
    if (in_front) rasterise_triangle(mask, w[0], w[1], w[2]);
  }
  const std::vector<int> ids = renderer.read_object_ids();
  std::vector<bool> out(ids.size());
  for (size_t i = 0; i < ids.size(); ++i) out[i] = mask.bits[i] != 0 && ids[i] == mirror_id;
  return out;
}

std::vector<bool> shown_in_mirror(const std::vector<float>& reflection) {
  std::vector<bool> shown(reflection.size());
  for (size_t i = 0; i < reflection.size(); ++i) shown[i] = reflection[i] >= 0.0f;
  return shown;
}

void expect_same_place(const Bounds& measured, const Bounds& expected) {
  ASSERT_GT(expected.count, 20u) << "the test's geometry must show in the mirror";
  EXPECT_NEAR(measured.x0, expected.x0, 1);
  EXPECT_NEAR(measured.x1, expected.x1, 1);
  EXPECT_NEAR(measured.y0, expected.y0, 1);
  EXPECT_NEAR(measured.y1, expected.y1, 1);
  EXPECT_NEAR(measured.cx, expected.cx, 1.0);
  EXPECT_NEAR(measured.cy, expected.cy, 1.0);
}

TEST(Reflection, ASphereOverAMirrorFloorShowsWhereItsMirrorImageProjects) {
  app::Exhibit mirror = open_test_exhibit(
      write_mirror_scene("ball", kBall + floor_with("reflect = 1.0\n")), kWidth, kHeight);
  frame::Renderer& renderer = *mirror.renderer;
  ASSERT_EQ(renderer.mirror_plane_count(), 1u);
  renderer.render(mirror.controls);
  const std::vector<float> reflection = renderer.read_reflection_visibility(mirror.controls);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  const scene::SceneObject& ball = renderer.scene().objects[0];
  const glm::mat4 mirrored =
      scene::reflection_matrix(glm::vec4(0.0f, 1.0f, 0.0f, 0.0f)) * ball.model;
  const std::vector<bool> shown = shown_in_mirror(reflection);
  expect_same_place(bounds_of(shown), bounds_of(predicted(ball.mesh, mirrored, renderer, 2)));
  for (float v : reflection) EXPECT_TRUE(v == -1.0f || (v >= 0.0f && v <= 1.0f)) << v;

  // The reflection darkens the mirror where it shows and touches no other pixel. (Read before
  // the next exhibit opens: its context becomes the current one.)
  const std::vector<uint8_t> with = renderer.read_output_rgba();
  const std::vector<uint8_t> without =
      rendered_rgba(write_mirror_scene("ball_plain", kBall + floor_with("")));
  long darker = 0, changed_elsewhere = 0;
  for (size_t i = 0; i < shown.size(); ++i) {
    for (size_t c = 0; c < 3; ++c) {
      const int difference = int(without[i * 4 + c]) - int(with[i * 4 + c]);
      if (shown[i])
        darker += difference;
      else
        changed_elsewhere += difference != 0;
    }
  }
  EXPECT_GT(darker, long(bounds_of(shown).count) * 3 * 8) << "the reflection's ink is missing";
  EXPECT_EQ(changed_elsewhere, 0);
}

TEST(Reflection, ACameraBelowTheMirrorSeesNoReflection) {
  const std::string eye = "[0.0, -2.0, 6.0]";
  app::Exhibit mirror = open_test_exhibit(
      write_mirror_scene("below", kBall + floor_with("reflect = 1.0\n"), eye), kWidth, kHeight);
  EXPECT_EQ(mirror.renderer->mirror_plane_count(), 0u);
  mirror.renderer->render(mirror.controls);
  for (float v : mirror.renderer->read_reflection_visibility(mirror.controls)) EXPECT_EQ(v, -1.0f);
  const std::vector<uint8_t> with = mirror.renderer->read_output_rgba();
  EXPECT_EQ(with, rendered_rgba(write_mirror_scene("below_plain", kBall + floor_with(""), eye)));
}

TEST(Reflection, NothingUnderTheFloorShowsInIt) {
  const std::string under =
      "[[object]]\nname = \"under\"\nmesh = \"sphere\"\nradius_m = 0.6\n"
      "translate_m = [0.0, -0.8, 0.0]\n";
  app::Exhibit mirror = open_test_exhibit(
      write_mirror_scene("under", under + floor_with("reflect = 1.0\n")), kWidth, kHeight);
  ASSERT_EQ(mirror.renderer->mirror_plane_count(), 1u);
  mirror.renderer->render(mirror.controls);
  EXPECT_EQ(bounds_of(shown_in_mirror(mirror.renderer->read_reflection_visibility(mirror.controls)))
                .count,
            0u);
}

TEST(Reflection, AnObjectPiercingTheMirrorShowsOnlyItsPartAbove) {
  // A post from 1 m under the floor to 0.3 m over it: its reflection is that 0.3 m, mirrored.
  const std::string post =
      "[[object]]\nname = \"post\"\nmesh = \"box\"\nsize_m = [0.4, 1.3, 0.4]\n"
      "translate_m = [0.0, -0.35, 0.0]\n";
  app::Exhibit mirror = open_test_exhibit(
      write_mirror_scene("piercing", post + floor_with("reflect = 1.0\n")), kWidth, kHeight);
  frame::Renderer& renderer = *mirror.renderer;
  renderer.render(mirror.controls);
  const scene::Mesh above_part = scene::make_box({.size_m = {0.4f, 0.3f, 0.4f}});
  const glm::mat4 mirrored_above = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -0.15f, 0.0f));
  expect_same_place(
      bounds_of(shown_in_mirror(renderer.read_reflection_visibility(mirror.controls))),
      bounds_of(predicted(above_part, mirrored_above, renderer, 2)));
}

TEST(Reflection, AMirrorBoxReflectsInEachFaceTheCameraSees) {
  // Seen from a corner: three faces, each a plane; the ball shows in the two facing it.
  const std::string path = write_mirror_scene(
      "box",
      "[[object]]\nname = \"ball\"\nmesh = \"sphere\"\nradius_m = 0.5\n"
      "translate_m = [1.4, 0.5, 1.4]\n[[object]]\nname = \"box\"\nmesh = \"box\"\n"
      "size_m = [1.2, 1.2, 1.2]\ntranslate_m = [0.0, 0.6, 0.0]\nreflect = 1.0\n" +
          floor_with(""),
      "[4.0, 3.0, 5.0]");
  app::Exhibit mirror = open_test_exhibit(path, kWidth, kHeight);
  ASSERT_EQ(mirror.renderer->mirror_plane_count(), 3u);
  mirror.renderer->render(mirror.controls);
  const std::vector<float> reflection =
      mirror.renderer->read_reflection_visibility(mirror.controls);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  const reference::SceneView view = reference::open_scene_view(
      {.scene = path, .set = {}, .width_px = kWidth, .height_px = kHeight});
  const std::vector<float> exact =
      reference::reflection_visibility(view.scene, view.camera, view.light, {});
  size_t shown = 0, exactly_shown = 0, differ = 0;
  for (size_t i = 0; i < exact.size(); ++i) {
    shown += reflection[i] >= 0.0f;
    exactly_shown += exact[i] >= 0.0f;
    differ += (reflection[i] >= 0.0f) != (exact[i] >= 0.0f);
  }
  ASSERT_GT(exactly_shown, 100u);  // the ball, the floor
  EXPECT_NEAR(double(shown), double(exactly_shown), 0.03 * double(exactly_shown));
  EXPECT_LT(double(differ), 0.06 * double(exactly_shown)) << "edge pixels only";
}

TEST(Reflection, ReflectZeroIsNoMirror) {
  app::Exhibit zero = open_test_exhibit(
      write_mirror_scene("zero", kBall + floor_with("reflect = 0.0\n")), kWidth, kHeight);
  EXPECT_EQ(zero.renderer->mirror_plane_count(), 0u);
  zero.renderer->render(zero.controls);
  const std::vector<uint8_t> with = zero.renderer->read_output_rgba();
  EXPECT_EQ(with, rendered_rgba(write_mirror_scene("zero_plain", kBall + floor_with(""))));
}

}  // namespace
}  // namespace hatchlight::testing
