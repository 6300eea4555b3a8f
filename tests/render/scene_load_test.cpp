// A scene load reads on a worker thread and tells the loop through its eventfd; the GL part
// runs in steps on the caller's thread. Errors (here: over the scene totals) come out of
// step() with their numbers, and a load dropped while reading is joined cleanly.
#include <gtest/gtest.h>
#include <poll.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "kiosk/scene_load.h"
#include "render_test_support.h"

namespace hatchlight::testing {
namespace {

constexpr int kWidth = 160, kHeight = 90;

std::string write_scene(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("hatchlight_load_" + std::to_string(getpid()) + "_" + name + ".toml"))
                               .string();
  std::ofstream(path) << text;
  return path;
}

// Sleeps in poll() on the load's eventfd until the worker is done (no spinning).
void wait_until_read(const app::SceneLoad& load) {
  pollfd fd{load.ready_fd(), POLLIN, 0};
  ASSERT_EQ(poll(&fd, 1, 60000), 1) << "the worker never said it was done";
  EXPECT_FALSE(load.reading());
}

TEST(SceneLoad, ReadsOnItsWorkerThenBuildsInSteps) {
  app::Exhibit shown = open_test_exhibit("default", kWidth, kHeight);  // the GL context
  app::SceneLoad load("analytic/sphere_over_plane", {"light.azimuth=20"}, kWidth, kHeight);
  wait_until_read(load);
  int steps = 0;
  while (!load.step()) ++steps;
  EXPECT_GT(steps, 2);  // the result, the renderer, then one technique per step
  std::unique_ptr<frame::Renderer> renderer = load.take_renderer();
  ASSERT_NE(renderer, nullptr);
  EXPECT_EQ(renderer->scene().name, "sphere_over_plane");
  EXPECT_EQ(load.take_controls().number("light.azimuth"), 20.0);
}

// The load's warm-up runs each technique on stand-in triangles, never on the new scene: its
// first frame still draws the G-buffer, and the volume technique's casters made on the
// worker give the very shadows of casters made on the loop (a renderer built in one piece).
TEST(SceneLoad, FirstFrameAfterTheLoadDrawsTheSceneAsARendererBuiltInOnePiece) {
  const std::vector<std::string> volume = {"technique=volume", "light.azimuth=30"};
  app::Exhibit built = open_test_exhibit("analytic/sphere_over_plane", kWidth, kHeight, volume);
  app::SceneLoad load("analytic/sphere_over_plane", volume, kWidth, kHeight);
  wait_until_read(load);
  while (!load.step()) {
  }
  std::unique_ptr<frame::Renderer> loaded = load.take_renderer();
  const control::ControlState controls = load.take_controls();
  const frame::PassesRun first = loaded->render(controls);
  EXPECT_TRUE(first.gbuffer) << "the warm-up drew the new scene's G-buffer";
  EXPECT_EQ(loaded->active_technique(), "volume");
  built.renderer->render(built.controls);
  const std::vector<float> expected = built.renderer->read_visibility();
  const std::vector<float> visibility = loaded->read_visibility();
  EXPECT_GT(std::count(expected.begin(), expected.end(), 0.0f), 100) << "no shadow to compare";
  EXPECT_EQ(visibility, expected);
}

TEST(SceneLoad, SceneOverTheTotalsFailsWithTheNumbers) {
  app::Exhibit shown = open_test_exhibit("default", kWidth, kHeight);
  std::string text = "[camera]\neye_m = [0, 2, 5]\n";
  for (int i = 0; i < 2; ++i)
    text += "[[object]]\nmesh = \"sphere\"\nsegments_around = 1024\nrings = 512\n";
  app::SceneLoad load(write_scene("over", text), {}, kWidth, kHeight);
  wait_until_read(load);
  try {
    load.step();
    ADD_FAILURE() << "a scene over the totals loaded";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what())
                  .find(":10: object[1].rings: the scene would have 2 097 152 "
                        "triangles; at most 1 048 576"),
              std::string::npos)
        << error.what();
  }
}

// A bad model file fails the load the same way (the kiosk then keeps the scene it shows).
TEST(SceneLoad, BadModelFileFailsWithItsLine) {
  const std::string model = (std::filesystem::temp_directory_path() /
                             ("hatchlight_load_" + std::to_string(getpid()) + "_bad.obj"))
                                .string();
  std::ofstream(model) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n";
  app::SceneLoad load(
      write_scene("model", "[camera]\neye_m = [0, 2, 5]\n[[object]]\nmodel = \"" + model + "\"\n"),
      {}, kWidth, kHeight);
  wait_until_read(load);
  try {
    load.step();
    ADD_FAILURE() << "a scene with a bad model loaded";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find(":4: object[0].model: " + model + ": "),
              std::string::npos)
        << error.what();
  }
  std::filesystem::remove(model);
}

TEST(SceneLoad, DroppedWhileReadingJoinsItsWorker) {
  std::string text = "[camera]\neye_m = [0, 2, 5]\n";
  for (int i = 0; i < 4; ++i)
    text += "[[object]]\nmesh = \"sphere\"\nsegments_around = 1024\nrings = 200\n";
  const std::string path = write_scene("dropped", text);
  for (int i = 0; i < 3; ++i) app::SceneLoad(path, {}, kWidth, kHeight);  // no crash, no leak
}

}  // namespace
}  // namespace hatchlight::testing
