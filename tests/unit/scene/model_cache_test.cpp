// The prepared-model cache: found by content, never trusted blindly (version, counts, sources,
// checksum), rebuilt when anything does not match.
#include <gtest/gtest.h>

#include <cstring>

#include "model_test_files.h"
#include "scene/content_hash.h"
#include "scene/model_cache.h"
#include "scene/model_loading.h"

namespace hatchlight::scene {
namespace {

using test::TempFolder;

CachedModel small_model() {
  CachedModel model;
  model.mesh.vertices = {{{0, 0, 0}, {0, 0, 1}, {0, 0}},
                         {{1, 0, 0}, {0, 0, 1}, {0, 0}},
                         {{0, 1, 0}, {0, 0, 1}, {0, 0}}};
  model.mesh.indices = {0, 1, 2};
  model.repair.imported_triangles = 1;
  model.repair.topology = {true, 1, 3, 1, 0, 0};
  model.sources = {{"/models/a.obj", 100, 42}, {"/models/a.bin", 36, 7}};
  return model;
}

// Sets the checksum right again after a test changed the body.
void reseal(std::string& bytes) {
  const std::uint64_t checksum = content_hash(std::string_view(bytes).substr(0, bytes.size() - 8));
  std::memcpy(bytes.data() + bytes.size() - 8, &checksum, 8);
}

TEST(ModelCache, RoundTrip) {
  const CachedModel model = small_model();
  auto decoded = decode_cached_model(encode_cached_model(model), 42);
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  EXPECT_EQ(decoded.value().mesh.indices, model.mesh.indices);
  EXPECT_EQ(decoded.value().mesh.vertices.size(), 3u);
  EXPECT_EQ(decoded.value().mesh.vertices[1].position_m, model.mesh.vertices[1].position_m);
  EXPECT_EQ(decoded.value().repair, model.repair);
  EXPECT_EQ(decoded.value().sources.size(), 2u);
  EXPECT_EQ(decoded.value().sources[1].path, "/models/a.bin");
}

TEST(ModelCache, AnythingAmissIsRefused) {
  const std::string good = encode_cached_model(small_model());
  EXPECT_FALSE(decode_cached_model(good, 43).ok());  // another model file
  EXPECT_FALSE(decode_cached_model(good.substr(0, good.size() - 5), 42).ok());
  EXPECT_FALSE(decode_cached_model("", 42).ok());
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x10;
  auto corrupt = decode_cached_model(flipped, 42);
  ASSERT_FALSE(corrupt.ok());
  EXPECT_NE(corrupt.error().find("checksum"), std::string::npos);
  // Resealed changes: the checksum passes and the fields themselves are checked.
  std::string version = good;
  version[8] = 99;
  reseal(version);
  auto old = decode_cached_model(version, 42);
  ASSERT_FALSE(old.ok());
  EXPECT_NE(old.error().find("version"), std::string::npos);
  std::string index = good;
  const std::uint32_t past = 3;
  std::memcpy(index.data() + index.size() - 8 - 4, &past, 4);  // the last index
  reseal(index);
  EXPECT_FALSE(decode_cached_model(index, 42).ok());
  std::string count = good;
  const std::uint64_t many = 1u << 30;
  const std::size_t vertex_count_at = count.size() - 8 - 3 * 4 - 3 * sizeof(Vertex) - 16;
  std::memcpy(count.data() + vertex_count_at, &many, 8);
  reseal(count);
  auto counts = decode_cached_model(count, 42);
  ASSERT_FALSE(counts.ok());
  EXPECT_NE(counts.error().find("counts"), std::string::npos);
}

// A glTF with its buffer in a separate file, as exporters write it: one triangle.
void write_gltf_triangle(const TempFolder& folder, float x) {
  std::string bin;
  for (glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(x, 0, 0), glm::vec3(0, 1, 0)})
    test::put(bin, p);
  test::write_text(folder.file("tri.bin"), bin);
  test::write_text(
      folder.file("tri.gltf"),
      R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":36,"uri":"tri.bin"}],)"
      R"("bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,)"
      R"("componentType":5126,"count":3,"type":"VEC3","max":[1,1,0],"min":[0,0,0]}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],)"
      R"("scenes":[{"nodes":[0]}]})");
}

TEST(ModelCache, LoadsFromTheCacheAndRebuildsWhatDoesNotMatch) {
  if (!model_import_available()) GTEST_SKIP() << "built without assimp";
  TempFolder folder;
  write_gltf_triangle(folder, 1.0f);
  ModelLoadOptions options;
  options.cache_dir = folder.file("cache");
  const std::string path = folder.file("tri.gltf");
  auto first = load_prepared_model(path, options);
  ASSERT_TRUE(first.ok()) << first.error();
  EXPECT_FALSE(first.value().from_cache);
  auto second = load_prepared_model(path, options);
  ASSERT_TRUE(second.ok()) << second.error();
  EXPECT_TRUE(second.value().from_cache);
  EXPECT_EQ(second.value().model.mesh.indices, first.value().model.mesh.indices);

  // A corrupt cache file is ignored, the model prepared again and the cache written anew.
  const std::string cache_file =
      model_cache_path(options.cache_dir, first.value().model.sources[0].content_hash);
  ASSERT_TRUE(std::filesystem::exists(cache_file));
  test::write_text(cache_file, "HLMODEL\nnot really");
  auto rebuilt = load_prepared_model(path, options);
  ASSERT_TRUE(rebuilt.ok()) << rebuilt.error();
  EXPECT_FALSE(rebuilt.value().from_cache);
  EXPECT_TRUE(load_prepared_model(path, options).value().from_cache);

  // The .bin changed under the same .gltf: the cache is stale, and the new triangle is read.
  write_gltf_triangle(folder, 2.0f);
  auto changed = load_prepared_model(path, options);
  ASSERT_TRUE(changed.ok()) << changed.error();
  EXPECT_FALSE(changed.value().from_cache);
  EXPECT_FLOAT_EQ(changed.value().model.mesh.bounds_max().x, 2.0f);
}

TEST(ModelCache, NoCacheDirectoryReadsTheModelEachTime) {
  if (!model_import_available()) GTEST_SKIP() << "built without assimp";
  TempFolder folder;
  write_gltf_triangle(folder, 1.0f);
  ModelLoadOptions options;
  options.cache_dir.clear();
  for (int i = 0; i < 2; ++i) {
    auto loaded = load_prepared_model(folder.file("tri.gltf"), options);
    ASSERT_TRUE(loaded.ok()) << loaded.error();
    EXPECT_FALSE(loaded.value().from_cache);
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder.path()), {}), 2);
}

}  // namespace
}  // namespace hatchlight::scene
