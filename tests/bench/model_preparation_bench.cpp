// Model import and preparation (issue 14): time per model and per 10^5 triangles, for the shared
// real meshes and a generated 1.6M-triangle sphere as binary STL and PLY (what scanners deliver).
// Each stage separately: import (assimp), repair (weld, drop, orient, topology), normals, hatch
// coordinates (and those alone: the curvature field and its charts, `hatch/`). Not a test: run
// build/tests/bench/model_preparation_bench by hand.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>

#include "../unit/scene/model_test_files.h"
#include "scene/mesh_normals.h"
#include "scene/mesh_repair.h"
#include "scene/model_hatch_coordinates.h"
#include "scene/model_import.h"
#include "scene/model_loading.h"

namespace hatchlight::scene {
namespace {

const std::string& dense_sphere(const char* extension) {
  static test::TempFolder folder;
  static std::string stl, ply;
  std::string& path = std::string(extension) == "stl" ? stl : ply;
  if (path.empty()) {
    static const test::TestTriangles sphere = test::uv_sphere(800, 1000);  // 1 598 000 triangles
    path = folder.file(std::string("sphere.") + extension);
    if (path.ends_with(".stl"))
      test::write_binary_stl(path, sphere);
    else
      test::write_ply(path, sphere, true);
  }
  return path;
}

enum class Stage { Import, Repair, Normals, All };

void prepare(benchmark::State& state, const std::string& path, Stage stage) {
  if (path.empty()) {
    state.SkipWithError("model not found (../shared/data/meshes absent?)");
    return;
  }
  std::size_t triangles = 0;
  for (auto _ : state) {
    auto model = import_model_file(path, ModelLimits{});
    if (!model.ok()) {
      state.SkipWithError(model.error().c_str());
      return;
    }
    if (stage == Stage::Import) {
      triangles = 0;
      for (const ImportedMesh& mesh : model.value().meshes) triangles += mesh.indices.size() / 3;
      continue;
    }
    auto repaired = repair_mesh(model.value());
    if (!repaired.ok()) {
      state.SkipWithError(repaired.error().c_str());
      return;
    }
    triangles = repaired.value().indices.size() / 3;
    if (stage == Stage::Repair) continue;
    Mesh mesh = smooth_normals(repaired.value().positions, repaired.value().indices,
                               kDefaultCreaseAngleDeg);
    if (stage == Stage::Normals) continue;
    assign_hatch_coordinates(mesh, kDefaultStrokesPerM);
    benchmark::DoNotOptimize(mesh.vertices.data());
  }
  state.counters["triangles"] = double(triangles);
  // Seconds per 10^5 triangles kept (shown as ms or us by the library).
  state.counters["per_1e5_triangles"] =
      benchmark::Counter(double(triangles) / 1e5, benchmark::Counter::kIsIterationInvariantRate |
                                                      benchmark::Counter::kInvert);
}

// The curvature field and charts alone, on the prepared mesh (as placement makes them).
void hatch_only(benchmark::State& state, const std::string& path) {
  if (path.empty()) {
    state.SkipWithError("model not found (../shared/data/meshes absent?)");
    return;
  }
  auto model = import_model_file(path, ModelLimits{});
  if (!model.ok()) {
    state.SkipWithError(model.error().c_str());
    return;
  }
  auto repaired = repair_mesh(model.value());
  if (!repaired.ok()) {
    state.SkipWithError(repaired.error().c_str());
    return;
  }
  const Mesh prepared =
      smooth_normals(repaired.value().positions, repaired.value().indices, kDefaultCreaseAngleDeg);
  HatchChartReport report;
  for (auto _ : state) {
    Mesh mesh = prepared;
    report = assign_hatch_coordinates(mesh, kDefaultStrokesPerM);
    benchmark::DoNotOptimize(mesh.vertices.data());
  }
  state.counters["triangles"] = double(report.triangles);
  state.counters["charts"] = double(report.charts);
  state.counters["seam_m_per_m2"] = report.seam_length_m / std::max(report.surface_m2, 1e-12);
  state.counters["per_1e5_triangles"] = benchmark::Counter(
      double(report.triangles) / 1e5,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The whole load with the cache off, in this process or in `hatchlight import-model` (spawn,
// the child's start, the import, its result written and read back): the isolation's cost.
void load(benchmark::State& state, const std::string& path, bool isolated) {
  if (path.empty()) {
    state.SkipWithError("model not found (../shared/data/meshes absent?)");
    return;
  }
  ModelLoadOptions options;
  options.cache_dir.clear();
  options.isolation.reset();
  if (isolated) options.isolation = isolation_for(HATCHLIGHT_BINARY, options.limits);
  for (auto _ : state) {
    auto loaded = load_prepared_model(path, options);
    if (!loaded.ok()) {
      state.SkipWithError(loaded.error().c_str());
      return;
    }
    benchmark::DoNotOptimize(loaded.value().model.mesh.vertices.data());
  }
}

void register_all() {
  for (bool isolated : {false, true}) {
    const std::string path = test::shared_mesh("spot.obj");
    benchmark::RegisterBenchmark(isolated ? "load/isolated/spot.obj" : "load/in_process/spot.obj",
                                 [path, isolated](benchmark::State& s) { load(s, path, isolated); })
        ->Unit(benchmark::kMillisecond);
  }
  for (const char* name : {"spot.obj", "fandisk.obj", "teapot.obj"}) {
    const std::string path = test::shared_mesh(name);
    benchmark::RegisterBenchmark((std::string("all/") + name).c_str(), [path](benchmark::State& s) {
      prepare(s, path, Stage::All);
    })->Unit(benchmark::kMillisecond);
  }
  for (const char* name : {"spot.obj", "fandisk.obj", "teapot.obj", "suzanne.obj"}) {
    const std::string path = test::shared_mesh(name);
    benchmark::RegisterBenchmark((std::string("hatch/") + name).c_str(), [path](
                                                                             benchmark::State& s) {
      hatch_only(s, path);
    })->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("hatch/sphere_1.6M.ply",
                               [](benchmark::State& s) { hatch_only(s, dense_sphere("ply")); })
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1);
  for (const char* extension : {"stl", "ply"}) {
    for (auto [stage, label] :
         {std::pair{Stage::Import, "import"}, std::pair{Stage::Repair, "+repair"},
          std::pair{Stage::Normals, "+normals"}, std::pair{Stage::All, "all"}}) {
      const std::string name = std::string(label) + "/sphere_1.6M." + extension;
      benchmark::RegisterBenchmark(name.c_str(),
                                   [extension, stage = stage](benchmark::State& s) {
                                     prepare(s, dense_sphere(extension), stage);
                                   })
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
    }
  }
}

}  // namespace
}  // namespace hatchlight::scene

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  hatchlight::scene::register_all();
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
