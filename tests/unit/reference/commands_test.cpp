// `hatchlight export` and `hatchlight reference` on the default exhibit, through their
// command-line parsers: export round-trips to the scene's triangles and camera; the reference
// has the knot's shadow on the disc and background exactly where no geometry is.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "app/export_command.h"
#include "app/reference_command.h"
#include "image/image_files.h"
#include "reference/scene_view.h"
#include "reference/world_triangles.h"

namespace hatchlight::app {
namespace {

std::string fresh_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("hatchlight_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

void run_command(std::vector<std::string> args) {
  CLI::App app("test");
  app.require_subcommand(1);
  add_reference_command(app);
  add_export_command(app);
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments reversed
  app.parse(args);
}

TEST(ExportCommand, RoundTripsTrianglesAndCamera) {
  const std::string out = fresh_dir("export");
  run_command({"export", "--scene", "default", "--width", "640", "--height", "360", "--out", out});
  const reference::SceneView view = reference::open_scene_view({"default", {}, 640, 360});
  const reference::WorldTriangles triangles =
      reference::collect_world_triangles(view.scene, reference::casts_or_receives);

  std::ifstream obj(out + "/scene.obj");
  ASSERT_TRUE(obj);
  std::vector<glm::vec3> vertices;
  std::vector<reference::Triangle> faces;
  for (std::string line; std::getline(obj, line);) {
    std::istringstream fields(line);
    std::string tag;
    fields >> tag;
    if (tag == "v") {
      glm::vec3 v;
      fields >> v.x >> v.y >> v.z;
      vertices.push_back(v);
    } else if (tag == "f") {
      size_t i, j, k;
      fields >> i >> j >> k;
      ASSERT_TRUE(i >= 1 && j >= 1 && k >= 1 && i <= vertices.size() && j <= vertices.size() &&
                  k <= vertices.size())
          << line;
      faces.push_back({vertices[i - 1], vertices[j - 1], vertices[k - 1]});
    } else {
      FAIL() << "only v and f lines: " << line;
    }
  }
  ASSERT_EQ(faces.size(), triangles.triangles.size());
  for (size_t i = 0; i < faces.size(); ++i) {
    ASSERT_EQ(faces[i].a, triangles.triangles[i].a) << "triangle " << i;
    ASSERT_EQ(faces[i].b, triangles.triangles[i].b) << "triangle " << i;
    ASSERT_EQ(faces[i].c, triangles.triangles[i].c) << "triangle " << i;
  }

  std::ifstream json_file(out + "/view.json");
  const nlohmann::json json = nlohmann::json::parse(json_file);
  EXPECT_EQ(json.at("width"), 640);
  EXPECT_EQ(json.at("height"), 360);
  const auto expect_matrix = [&](const char* field, const glm::mat4& expected) {
    ASSERT_EQ(json.at(field).size(), 16u) << field;
    for (int i = 0; i < 16; ++i) {
      EXPECT_EQ(json.at(field)[i].get<float>(), glm::value_ptr(expected)[i])
          << field << "[" << i << "]";
    }
  };
  expect_matrix("view", view.scene.camera.view());
  expect_matrix("proj", view.scene.camera.projection(640.0f / 360.0f));
  const nlohmann::json& light = json.at("light");
  // The default exhibit's point light has light.radius 0.2 m by default: an area light.
  EXPECT_EQ(light.at("type"), "area");
  EXPECT_EQ(light.at("radius").get<float>(), 0.2f);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(light.at("position")[i].get<float>(), view.light.pose.position_m[i]);
    EXPECT_EQ(light.at("direction")[i].get<float>(), view.light.pose.direction[i]);
  }
}

TEST(ExportCommand, PointLightWithoutRadiusIsPoint) {
  const std::string out = fresh_dir("export_point");
  run_command({"export", "--set", "light.radius=0", "--out", out});
  std::ifstream json_file(out + "/view.json");
  EXPECT_EQ(nlohmann::json::parse(json_file).at("light").at("type"), "point");
}

TEST(ExportCommand, BadSetNamesTheKey) {
  try {
    run_command({"export", "--set", "light.elevation=100", "--out", fresh_dir("export_bad")});
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("light.elevation"), std::string::npos) << error.what();
  }
}

// Whether the camera ray through pixel (i, j) (j from the bottom) meets the disc of radius
// `radius_m` in the plane y = 0, and how far inside the rim it lands.
float disc_hit_margin_m(const reference::CameraView& camera, int i, int j, float radius_m) {
  const glm::mat4 inverse = glm::inverse(camera.projection * camera.view);
  const float x = (i + 0.5f) / camera.width_px * 2.0f - 1.0f;
  const float y = (j + 0.5f) / camera.height_px * 2.0f - 1.0f;
  const glm::vec4 near = inverse * glm::vec4(x, y, -1.0f, 1.0f);
  const glm::vec4 far = inverse * glm::vec4(x, y, 1.0f, 1.0f);
  const glm::vec3 a = glm::vec3(near) / near.w, b = glm::vec3(far) / far.w;
  if ((a.y > 0.0f) == (b.y > 0.0f)) return -1.0f;
  const glm::vec3 on_plane = a + (b - a) * (a.y / (a.y - b.y));
  return radius_m - glm::length(glm::vec2(on_plane.x, on_plane.z));
}

TEST(ReferenceCommand, DefaultExhibitHasTheKnotsShadowOnTheDisc) {
  const std::string out = fresh_dir("reference");
  run_command({"reference", "--width", "320", "--height", "180", "--out", out});
  const image::PfmImage image = image::read_pfm(out + "/visibility.pfm");
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 180);
  const reference::SceneView view = reference::open_scene_view({"default", {}, 320, 180});
  const float disc_radius_m = 4.2f;  // config/scenes/default.toml
  // The disc's polygon is inscribed in the circle; stay a little inside or outside its rim.
  const float rim_margin_m = 0.01f;
  int on_disc = 0, lit_on_disc = 0, shadowed = 0, background = 0;
  for (int j = 0; j < image.height; ++j) {
    for (int i = 0; i < image.width; ++i) {
      const float v = image.values[size_t(j) * image.width + i];
      ASSERT_TRUE(v == -1.0f || (v >= 0.0f && v <= 1.0f)) << v;
      const float margin_m = disc_hit_margin_m(view.camera, i, j, disc_radius_m);
      if (margin_m > rim_margin_m) {
        EXPECT_NE(v, -1.0f) << "pixel " << i << "," << j << " sees the disc";
        ++on_disc;
        if (v == 1.0f) ++lit_on_disc;
      }
      if (v == -1.0f) {
        ++background;
        EXPECT_LT(margin_m, rim_margin_m) << "pixel " << i << "," << j << " is on the disc";
      }
      if (v == 0.0f) ++shadowed;
    }
  }
  EXPECT_GT(shadowed, 500);
  EXPECT_GT(background, 10000);
  EXPECT_GT(lit_on_disc, on_disc / 2);
  EXPECT_LT(lit_on_disc, on_disc);
}

TEST(ReferenceCommand, ZeroRadiusAreaEqualsHard) {
  const std::string hard = fresh_dir("reference_hard"), area = fresh_dir("reference_area");
  run_command({"reference", "--width", "160", "--height", "90", "--out", hard});
  run_command({"reference", "--width", "160", "--height", "90", "--mode", "area", "--set",
               "light.radius=0", "--out", area});
  EXPECT_EQ(image::read_pfm(hard + "/visibility.pfm").values,
            image::read_pfm(area + "/visibility.pfm").values);
}

TEST(ReferenceCommand, AMirrorSceneAlsoWritesWhatItsMirrorsShow) {
  const std::string mirror = fresh_dir("reference_mirror"), plain = fresh_dir("reference_plain");
  run_command({"reference", "--scene",
               std::string(HATCHLIGHT_SOURCE_DIR) + "/config/scenes/hard/mirror_piercing.toml",
               "--width", "160", "--height", "90", "--out", mirror});
  const image::PfmImage visibility = image::read_pfm(mirror + "/visibility.pfm");
  const image::PfmImage reflection = image::read_pfm(mirror + "/reflection.pfm");
  ASSERT_EQ(reflection.width, 160);
  ASSERT_EQ(reflection.height, 90);
  int shown = 0, lit = 0;
  for (size_t i = 0; i < reflection.values.size(); ++i) {
    const float v = reflection.values[i];
    ASSERT_TRUE(v == -1.0f || (v >= 0.0f && v <= 1.0f)) << v;
    if (v == -1.0f) continue;
    EXPECT_NE(visibility.values[i], -1.0f) << "a reflection off every surface";
    ++shown;
    lit += v == 1.0f;
  }
  EXPECT_GT(shown, 50);   // the ball and the post in the disc
  EXPECT_GT(lit, 0);      // the sides towards the light
  EXPECT_LT(lit, shown);  // and their undersides in their own shadow
  run_command({"reference", "--width", "160", "--height", "90", "--out", plain});
  EXPECT_FALSE(std::filesystem::exists(plain + "/reflection.pfm")) << "a scene without mirrors";
}

}  // namespace
}  // namespace hatchlight::app
