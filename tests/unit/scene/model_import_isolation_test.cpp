// The model import in a child process (scene/model_import_child.h): the real `hatchlight
// import-model` gives the same model and the same errors as the in-process import (the fuzz
// seeds that crashed, hung and aborted assimp among them), and a child that crashes, hangs or
// writes garbage (child_process_helper) is a named error, in a scene file's error too.
#include "scene/model_import_child.h"

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "../control/child_crash_signal.h"
#include "model_test_files.h"
#include "scene/model_loading.h"
#include "scene/scene.h"

namespace hatchlight::scene {
namespace {

const std::string kSeeds = HATCHLIGHT_SOURCE_DIR "/tests/fuzz/model/";

ModelLoadOptions in_process() {
  ModelLoadOptions options;
  options.cache_dir.clear();
  options.isolation.reset();
  return options;
}

ModelLoadOptions isolated(const std::string& executable, const std::string& cache_dir = {}) {
  ModelLoadOptions options;
  options.cache_dir = cache_dir;
  options.isolation = isolation_for(executable, options.limits);
  return options;
}

// The helper plays the importer; HATCHLIGHT_TEST_CHILD says how it misbehaves.
class HelperMode {
 public:
  explicit HelperMode(const char* mode) { ::setenv("HATCHLIGHT_TEST_CHILD", mode, 1); }
  ~HelperMode() { ::unsetenv("HATCHLIGHT_TEST_CHILD"); }
};

std::string write_sphere(const test::TempFolder& folder) {
  const std::string path = folder.file("sphere.ply");
  test::write_ply(path, test::uv_sphere(8, 12), true);
  return path;
}

TEST(ModelImportIsolation, TheChildGivesTheSameModelAsTheInProcessImport) {
  if (!model_import_available()) GTEST_SKIP() << "built without assimp";
  const test::TempFolder folder;
  const std::string path = write_sphere(folder);
  auto here = load_prepared_model(path, in_process());
  auto there = load_prepared_model(path, isolated(HATCHLIGHT_BINARY));
  ASSERT_TRUE(here) << here.error();
  ASSERT_TRUE(there) << there.error();
  const Mesh& a = here.value().model.mesh;
  const Mesh& b = there.value().model.mesh;
  EXPECT_EQ(a.indices, b.indices);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    EXPECT_EQ(a.vertices[i].position_m, b.vertices[i].position_m);
  }
  EXPECT_EQ(here.value().model.repair.welded_vertices, there.value().model.repair.welded_vertices);
  // No temporary folder is left behind when the cache is off.
  for (const auto& entry : std::filesystem::directory_iterator(folder.path())) {
    EXPECT_EQ(entry.path().filename(), "sphere.ply");
  }
}

TEST(ModelImportIsolation, TheChildWritesTheCacheThatTheNextLoadReads) {
  if (!model_import_available()) GTEST_SKIP() << "built without assimp";
  const test::TempFolder folder;
  const std::string path = write_sphere(folder);
  const std::string cache = folder.file("cache");
  auto first = load_prepared_model(path, isolated(HATCHLIGHT_BINARY, cache));
  ASSERT_TRUE(first) << first.error();
  EXPECT_FALSE(first.value().from_cache);
  // The second load must not spawn: the helper in "crash" mode would fail it.
  const HelperMode crash("crash");
  auto second = load_prepared_model(path, isolated(CHILD_PROCESS_HELPER, cache));
  ASSERT_TRUE(second) << second.error();
  EXPECT_TRUE(second.value().from_cache);
}

// The three files that crashed, hung and aborted Debian's assimp 5.2 are refused by the
// import's pre-checks with the same words in the child as in-process; never a crash.
TEST(ModelImportIsolation, TheFuzzSeedsThatBrokeAssimpAreNamedErrors) {
  if (!model_import_available()) GTEST_SKIP() << "built without assimp";
  for (const char* seed :
       {"crash-ply-header-without-end.ply", "timeout-ply-elements-without-properties.ply",
        "abort-ply-triangulate-assert.ply"}) {
    SCOPED_TRACE(seed);
    auto here = load_prepared_model(kSeeds + seed, in_process());
    auto there = load_prepared_model(kSeeds + seed, isolated(HATCHLIGHT_BINARY));
    ASSERT_FALSE(there);
    ASSERT_FALSE(here);
    EXPECT_EQ(there.error(), here.error());
    EXPECT_EQ(there.error().find("the importer"), std::string::npos) << there.error();
  }
}

TEST(ModelImportIsolation, ACrashingImporterIsANamedError) {
  const test::TempFolder folder;
  const std::string path = write_sphere(folder);
  const HelperMode crash("crash");
  auto loaded = load_prepared_model(path, isolated(CHILD_PROCESS_HELPER));
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error(), testing::importer_crash_message());
}

TEST(ModelImportIsolation, AHangingImporterIsKilled) {
  const test::TempFolder folder;
  const std::string path = write_sphere(folder);
  const HelperMode hang("hang");
  ModelLoadOptions options = isolated(CHILD_PROCESS_HELPER);
  options.isolation->limits.wall_timeout_s = 0.3;
  auto loaded = load_prepared_model(path, options);
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error(), "the importer took longer than 0.3 s");
}

TEST(ModelImportIsolation, ATruncatedResultIsRefusedAndNotLeftInTheCache) {
  const test::TempFolder folder;
  const std::string path = write_sphere(folder);
  const std::string cache = folder.file("cache");
  const HelperMode truncated("truncated");
  auto loaded = load_prepared_model(path, isolated(CHILD_PROCESS_HELPER, cache));
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().rfind("the importer wrote a bad result (", 0), 0u) << loaded.error();
  EXPECT_TRUE(std::filesystem::is_empty(cache + "/models"));
}

TEST(ModelImportIsolation, TheImportersOwnMessageIsPassedOn) {
  const test::TempFolder folder;
  const std::string path = write_sphere(folder);
  const HelperMode fail("fail");
  auto loaded = load_prepared_model(path, isolated(CHILD_PROCESS_HELPER));
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error(), "nothing to draw: no triangles");
}

TEST(ModelImportIsolation, ASceneNamesTheCrashAtItsModelField) {
  const test::TempFolder folder;
  write_sphere(folder);
  const std::string scene_path = folder.file("scene.toml");
  test::write_text(scene_path,
                   "[camera]\neye_m = [0, 1, 5]\n\n[[object]]\nmodel = \"sphere.ply\"\n");
  ::setenv("HATCHLIGHT_CACHE_DIR", "off", 1);
  set_model_import_isolation(isolation_for(CHILD_PROCESS_HELPER, ModelLimits{}));
  const HelperMode crash("crash");
  std::string message;
  try {
    (void)load_scene_file(scene_path);
  } catch (const SceneError& error) {
    message = error.what();
  }
  set_model_import_isolation(std::nullopt);
  ::unsetenv("HATCHLIGHT_CACHE_DIR");
  EXPECT_EQ(message,
            scene_path + ":5: object[0].model: sphere.ply: " + testing::importer_crash_message());
}

}  // namespace
}  // namespace hatchlight::scene
