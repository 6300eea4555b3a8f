// The model import through assimp: the only file that includes its headers. Every file assimp
// opens (the model, a glTF's buffers, an OBJ's materials) goes through read_input_file with what
// is left of the model's byte cap, so a hostile URI (a device node, a huge file) is refused
// unread; the node tree is walked here (transforms flattened, each mesh instance counted
// against the caps before it is copied).
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string_view>
#include <utility>

#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <spdlog/fmt/fmt.h>

#include "control/util/input_file.h"
#include "scene/content_hash.h"
#include "scene/model_import.h"
#include "scene/scene_totals.h"

namespace hatchlight::scene {
namespace {

// A node tree deeper than this, or with more mesh instances, is refused: real files have tens.
constexpr int kMaxNodeDepth = 256;
constexpr std::uint64_t kMaxMeshInstances = std::uint64_t(1) << 16;
// Real headers are a few hundred bytes (a comment per scanner setting at most).
constexpr std::size_t kMaxPlyHeaderBytes = std::size_t(1) << 16;

class BytesStream : public Assimp::IOStream {
 public:
  explicit BytesStream(std::shared_ptr<const std::string> bytes)
      : holder_(std::move(bytes)), bytes_(*holder_) {}
  size_t Read(void* buffer, size_t size, size_t count) override {
    if (size == 0) return 0;
    const size_t items = std::min(count, (bytes_.size() - position_) / size);
    std::memcpy(buffer, bytes_.data() + position_, items * size);
    position_ += items * size;
    return items;
  }
  size_t Write(const void*, size_t, size_t) override { return 0; }
  // As assimp's MemoryIOStream: from the end, the offset counts backwards.
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    const size_t size = bytes_.size();
    size_t target = offset;
    if (origin == aiOrigin_CUR) {
      if (offset > size - position_) return aiReturn_FAILURE;
      target = position_ + offset;
    } else if (origin == aiOrigin_END) {
      if (offset > size) return aiReturn_FAILURE;
      target = size - offset;
    }
    if (target > size) return aiReturn_FAILURE;
    position_ = target;
    return aiReturn_SUCCESS;
  }
  size_t Tell() const override { return position_; }
  size_t FileSize() const override { return bytes_.size(); }
  void Flush() override {}

 private:
  std::shared_ptr<const std::string> holder_;
  const std::string& bytes_;
  size_t position_ = 0;
};

// Reads through read_input_file, under one byte budget for all the files of a model.
class CappedFileSystem : public Assimp::IOSystem {
 public:
  explicit CappedFileSystem(std::size_t budget_bytes) : budget_bytes_(budget_bytes) {}

  bool Exists(const char* path) const override {
    std::error_code error;
    return std::filesystem::exists(path, error);
  }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* path, const char* mode) override {
    if (std::strchr(mode, 'w') != nullptr || std::strchr(mode, 'a') != nullptr) return nullptr;
    // The importer opens the model more than once (to sniff its format, then to read it).
    for (const Opened& opened : opened_) {
      if (opened.source.path == path) return new BytesStream(opened.bytes);
    }
    auto bytes = util::read_input_file(path, budget_bytes_, "a model and the files it refers to");
    if (!bytes) {
      // The model itself is named by the caller; a file it refers to is named here.
      if (refusal_.empty()) {
        refusal_ = opened_.empty() ? bytes.error().message : bytes.error().describe();
      }
      return nullptr;
    }
    budget_bytes_ -= bytes.value().size();
    auto kept = std::make_shared<const std::string>(std::move(bytes).value());
    opened_.push_back({{path, kept->size(), content_hash(*kept)}, kept});
    return new BytesStream(kept);
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

  const std::string& refusal() const { return refusal_; }
  // The model file first.
  std::vector<ImportedSource> sources(const std::string& model_path) const {
    std::vector<ImportedSource> sources;
    for (const Opened& opened : opened_) {
      if (opened.source.path == model_path)
        sources.insert(sources.begin(), opened.source);
      else
        sources.push_back(opened.source);
    }
    return sources;
  }

 private:
  std::size_t budget_bytes_;
  struct Opened {
    ImportedSource source;
    std::shared_ptr<const std::string> bytes;  // shared with its open streams
  };
  std::string refusal_;  // the first file refused, which is usually why the import failed
  std::vector<Opened> opened_;
};

// assimp 5.2 turns a PLY `tristrips` element into one triangle (later versions read the whole
// strip): a scan saved as strips would show as a single triangle, so it is refused instead.
bool ply_has_triangle_strips(std::string_view bytes) {
  const std::string_view header = bytes.substr(0, bytes.find("end_header"));
  return header.find("element tristrips") != std::string_view::npos;
}

// assimp's PLY reader allocates what the header claims before it reads the body, so a 1 kB file
// claiming 10^8 vertices would take gigabytes. The least each element can take is checked
// against the bytes after the header first: a binary element its scalars' sizes and each list's
// count, an ASCII one two characters ("0 ") a property, any element at least one byte. Only the
// header's counts are read here; the parsing is assimp's.
std::string ply_claims_past_its_size(std::string_view bytes) {
  // assimp 5.2 reads past the end of a header that never ends (found by fuzz_model).
  const std::size_t end = bytes.find("end_header");
  if (end == std::string_view::npos) return "the PLY header has no end_header line";
  if (end > kMaxPlyHeaderBytes) {
    return fmt::format("the PLY header is longer than {} bytes", count_text(kMaxPlyHeaderBytes));
  }
  const std::size_t body_start = bytes.find('\n', end);
  const std::uint64_t body =
      body_start == std::string_view::npos ? 0 : bytes.size() - body_start - 1;
  bool binary = false;
  std::uint64_t least = 0, count = 0, per_element = 0;
  std::string element;
  // An element of no property still costs assimp a step each: at least a byte (fuzz_model found
  // 4 000 000 000 of them in a 300-byte file, which kept it busy for minutes).
  auto close_element = [&] {
    const std::uint64_t each = std::max<std::uint64_t>(per_element, 1);
    least += count > 0 && each > ~std::uint64_t(0) / count ? ~std::uint64_t(0) : count * each;
  };
  auto type_bytes = [&](const std::string& type) -> std::uint64_t {
    if (!binary) return 2;
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "double" || type == "float64") return 8;
    return 4;
  };
  std::istringstream header{std::string(bytes.substr(0, end))};
  for (std::string line; std::getline(header, line);) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      std::string format;
      words >> format;
      binary = format != "ascii";
    } else if (keyword == "element") {
      close_element();
      words >> element >> count;
      per_element = 0;
    } else if (keyword == "property") {
      std::string type, count_type;
      words >> type;
      if (type == "list") {
        words >> count_type;
        per_element += type_bytes(count_type);
      } else {
        per_element += type_bytes(type);
      }
    }
  }
  close_element();
  if (least <= body) return {};
  return fmt::format("the PLY header claims at least {} bytes of elements, but {} follow it",
                     count_text(least), count_text(body));
}

bool mirrors(const aiMatrix4x4& m) { return m.Determinant() < 0.0f; }

class NodeWalker {
 public:
  NodeWalker(const aiScene& scene, const ModelLimits& limits) : scene_(scene), limits_(limits) {}

  // The error, or empty.
  std::string walk(const aiNode& node, const aiMatrix4x4& parent, int depth,
                   std::vector<ImportedMesh>& out) {
    if (depth > kMaxNodeDepth) return fmt::format("node tree deeper than {}", kMaxNodeDepth);
    const aiMatrix4x4 transform = parent * node.mTransformation;
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
      if (node.mMeshes[i] >= scene_.mNumMeshes) return "a node refers to a mesh that is not there";
      if (++instances_ > kMaxMeshInstances) {
        return fmt::format("more than {} mesh instances", count_text(kMaxMeshInstances));
      }
      if (std::string error = add_mesh(*scene_.mMeshes[node.mMeshes[i]], transform, out);
          !error.empty()) {
        return error;
      }
    }
    for (unsigned i = 0; i < node.mNumChildren; ++i) {
      if (std::string error = walk(*node.mChildren[i], transform, depth + 1, out); !error.empty())
        return error;
    }
    return {};
  }

 private:
  std::string add_mesh(const aiMesh& mesh, const aiMatrix4x4& transform,
                       std::vector<ImportedMesh>& out) {
    std::uint64_t mesh_triangles = 0;  // a polygon of n corners is n - 2 (points, lines: none)
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      mesh_triangles += std::max(mesh.mFaces[f].mNumIndices, 2u) - 2;
    }
    if (mesh_triangles == 0) return {};
    triangles_ += mesh_triangles;
    const bool has_normals = mesh.mNormals != nullptr;
    bytes_ += std::uint64_t(mesh.mNumVertices) * sizeof(glm::vec3) * (has_normals ? 2 : 1) +
              mesh_triangles * 3 * sizeof(std::uint32_t);
    if (triangles_ > limits_.max_triangles) {
      return fmt::format("more than {} triangles ({} so far); at most {} in one model",
                         count_text(limits_.max_triangles), count_text(triangles_),
                         count_text(limits_.max_triangles));
    }
    if (bytes_ > limits_.max_bytes) {
      return fmt::format("{} bytes of mesh data; at most {} ({} MiB) in one model",
                         count_text(bytes_), count_text(limits_.max_bytes),
                         limits_.max_bytes >> 20);
    }
    ImportedMesh imported;
    imported.name = mesh.mName.C_Str();
    imported.positions.reserve(mesh.mNumVertices);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      imported.positions.emplace_back(p.x, p.y, p.z);
    }
    if (has_normals) {
      aiMatrix3x3 normal_transform(transform);
      normal_transform.Inverse().Transpose();
      imported.normals.reserve(mesh.mNumVertices);
      for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        const aiVector3D n = normal_transform * mesh.mNormals[v];
        imported.normals.emplace_back(n.x, n.y, n.z);
      }
    }
    const bool flip = mirrors(transform);  // a mirrored instance turns its triangles inside out
    imported.indices.reserve(mesh_triangles * 3);
    // Polygons as fans from their first corner. assimp's own triangulation (ear clipping, right
    // for concave polygons too) is not used: Debian builds it with ai_assert on, and fuzz_model
    // found a PLY on which it aborts the process. Exhibit files' polygons are quads (OBJ).
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      for (unsigned k = 1; k + 1 < face.mNumIndices; ++k) {
        imported.indices.push_back(face.mIndices[0]);
        imported.indices.push_back(face.mIndices[flip ? k + 1 : k]);
        imported.indices.push_back(face.mIndices[flip ? k : k + 1]);
      }
    }
    out.push_back(std::move(imported));
    return {};
  }

  const aiScene& scene_;
  const ModelLimits& limits_;
  std::uint64_t instances_ = 0;
  std::uint64_t triangles_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace

bool model_import_available() { return true; }

control::Result<ImportedModel, std::string> import_model_file(const std::string& path,
                                                              const ModelLimits& limits) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (extension != ".gltf" && extension != ".glb" && extension != ".obj" && extension != ".ply" &&
      extension != ".stl") {
    return std::string("unknown kind of model (expected .gltf, .glb, .obj, .ply or .stl)");
  }
  if (extension == ".ply") {
    // Sniffed from the start of the file only: the cap on the whole is read_input_file's.
    auto bytes = util::read_input_file(path, limits.max_file_bytes, "a model");
    if (!bytes) return bytes.error().message;
    if (std::string claim = ply_claims_past_its_size(bytes.value()); !claim.empty()) return claim;
    // Refused before assimp reads them: its strip reader also leaks a face per strip.
    if (ply_has_triangle_strips(bytes.value())) {
      return std::string(
          "PLY triangle strips (element tristrips) are not read correctly by this build's import "
          "library (assimp 5.2 keeps one triangle of each strip); save the model with faces");
    }
  }
  Assimp::Importer importer;
  auto* files = new CappedFileSystem(limits.max_file_bytes);
  importer.SetIOHandler(files);  // the importer owns it from here
  importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
  // Only the validation (indices in range, counts consistent); it reports, it does not assert.
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (scene == nullptr) {
    // A refused file (missing, too big, a device) explains more than the parser's complaint.
    if (!files->refusal().empty()) return files->refusal();
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "cannot be read";
    return "not a readable model: " + why;
  }
  ImportedModel model;
  if (scene->mRootNode != nullptr) {
    NodeWalker walker(*scene, limits);
    if (std::string error = walker.walk(*scene->mRootNode, aiMatrix4x4(), 0, model.meshes);
        !error.empty()) {
      return error;
    }
  }
  model.sources = files->sources(path);
  return model;
}

}  // namespace hatchlight::scene
