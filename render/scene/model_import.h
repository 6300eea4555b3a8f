#pragma once
// Reading a model file (glTF 2.0 / GLB, OBJ, PLY, STL) into plain triangles: the one interface
// between the import library (assimp, in model_import_assimp.cpp only) and the preparation
// (mesh_repair.h, mesh_normals.h), which compiles and tests without it. Node transforms are
// flattened into the positions; polygons are triangulated; points and lines are left out.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "control/util/result.h"

namespace hatchlight::scene {

struct ImportedMesh {
  std::string name;                    // the file's name for it, may be empty
  std::vector<glm::vec3> positions;    // in the file's units and axes
  std::vector<glm::vec3> normals;      // empty, or one per position (the file's)
  std::vector<std::uint32_t> indices;  // triangles; not yet checked against positions
};

// A file the import opened (the model, a glTF's .bin, an OBJ's .mtl): what the cache checks.
struct ImportedSource {
  std::string path;
  std::uint64_t bytes = 0;
  std::uint64_t content_hash = 0;  // content_hash.h
};

struct ImportedModel {
  std::vector<ImportedMesh> meshes;
  std::vector<ImportedSource> sources;  // the model file first
};

// What one model may be, checked before the import copies it out (the scene's totals,
// scene_totals.h, are applied after the preparation, to what is drawn).
struct ModelLimits {
  // The model file and every file it refers to, together: read_input_file's cap.
  std::size_t max_file_bytes = std::size_t(256) << 20;
  // Before welding and repair; the scene's own cap (2^20) applies to what is kept.
  std::uint64_t max_triangles = std::uint64_t(1) << 22;
  // Positions, normals and indices as imported.
  std::uint64_t max_bytes = std::uint64_t(256) << 20;
};

// The error's text names no path: the caller prefixes it ("PATH: message").
control::Result<ImportedModel, std::string> import_model_file(const std::string& path,
                                                              const ModelLimits& limits);

// Whether this build reads model files (assimp was found); import_model_file says why not.
bool model_import_available();

}  // namespace hatchlight::scene
