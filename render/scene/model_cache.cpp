#include "scene/model_cache.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <type_traits>

#include "scene/content_hash.h"

namespace hatchlight::scene {
namespace {

constexpr char kCacheMagic[8] = {'H', 'L', 'M', 'O', 'D', 'E', 'L', '\n'};
// Bump when the preparation's result changes (weld, repair, normals, hatch coordinates, this
// layout). 2: hatch coordinates are the curvature-following charts (model_hatch_coordinates.h).
// 3: the field smoothed by distance, charts turned to their mean field. 4: charts' coordinates
// projected from the mesh's origin, not each seed.
constexpr std::uint32_t kCacheFormatVersion = 4;
constexpr std::size_t kMaxCachedPathBytes = 4096;
constexpr std::uint32_t kMaxCachedSources = 1024;
static_assert(sizeof(Vertex) == 32 && std::is_trivially_copyable_v<Vertex>);

class CacheWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void put_bytes(const void* data, std::size_t size) {
    bytes_.append(static_cast<const char*>(data), size);
  }
  std::string take() { return std::move(bytes_); }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class CacheReader {
 public:
  explicit CacheReader(std::string_view bytes) : bytes_(bytes) {}
  template <class T>
  bool get(T& value) {
    return get_bytes(&value, sizeof(T));
  }
  bool get_bytes(void* out, std::size_t size) {
    if (size > bytes_.size() - position_) return false;
    std::memcpy(out, bytes_.data() + position_, size);
    position_ += size;
    return true;
  }
  std::size_t left() const { return bytes_.size() - position_; }

 private:
  std::string_view bytes_;
  std::size_t position_ = 0;
};

void put_report(CacheWriter& out, const RepairReport& r) {
  for (std::uint64_t value :
       {r.imported_vertices, r.imported_triangles, r.welded_vertices, r.degenerate_triangles,
        r.repeated_triangles, r.flipped_triangles, r.topology.components, r.topology.boundary_edges,
        r.topology.holes, r.topology.non_manifold_edges, r.topology.non_orientable_components}) {
    out.put(value);
  }
}

bool get_report(CacheReader& in, RepairReport& r) {
  r.topology.known = true;
  for (std::uint64_t* value :
       {&r.imported_vertices, &r.imported_triangles, &r.welded_vertices, &r.degenerate_triangles,
        &r.repeated_triangles, &r.flipped_triangles, &r.topology.components,
        &r.topology.boundary_edges, &r.topology.holes, &r.topology.non_manifold_edges,
        &r.topology.non_orientable_components}) {
    if (!in.get(*value)) return false;
  }
  return true;
}

}  // namespace

std::string model_cache_path(const std::string& cache_dir, std::uint64_t model_hash) {
  char hex[17];
  return (std::filesystem::path(cache_dir) / "models" /
          (std::string(hash_hex(model_hash, hex)) + ".mesh"))
      .string();
}

std::string model_cache_dir() {
  if (const char* own = std::getenv("HATCHLIGHT_CACHE_DIR")) {
    return std::strcmp(own, "off") == 0 ? std::string() : std::string(own);
  }
  if (const char* systemd = std::getenv("CACHE_DIRECTORY"); systemd && *systemd) {
    // systemd may list several, separated by ':'; ours names one.
    return std::string(systemd).substr(0, std::string(systemd).find(':'));
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
    return (std::filesystem::path(xdg) / "hatchlight").string();
  }
  if (const char* home = std::getenv("HOME"); home && *home) {
    return (std::filesystem::path(home) / ".cache" / "hatchlight").string();
  }
  return {};
}

std::string encode_cached_model(const CachedModel& model) {
  CacheWriter out;
  out.put_bytes(kCacheMagic, sizeof(kCacheMagic));
  out.put(kCacheFormatVersion);
  out.put(std::uint32_t(model.sources.size()));
  for (const ImportedSource& source : model.sources) {
    out.put(std::uint32_t(source.path.size()));
    out.put_bytes(source.path.data(), source.path.size());
    out.put(source.bytes);
    out.put(source.content_hash);
  }
  put_report(out, model.repair);
  out.put(std::uint64_t(model.mesh.vertices.size()));
  out.put(std::uint64_t(model.mesh.indices.size()));
  out.put_bytes(model.mesh.vertices.data(), model.mesh.vertices.size() * sizeof(Vertex));
  out.put_bytes(model.mesh.indices.data(), model.mesh.indices.size() * sizeof(std::uint32_t));
  out.put(content_hash(out.bytes()));
  return out.take();
}

control::Result<CachedModel, std::string> decode_cached_model(std::string_view bytes,
                                                              std::uint64_t model_hash) {
  std::uint64_t checksum = 0;
  if (bytes.size() < sizeof(kCacheMagic) + sizeof(checksum)) return std::string("too short");
  std::memcpy(&checksum, bytes.data() + bytes.size() - sizeof(checksum), sizeof(checksum));
  const std::string_view body = bytes.substr(0, bytes.size() - sizeof(checksum));
  if (content_hash(body) != checksum) return std::string("checksum does not match");
  CacheReader in(body);
  char magic[sizeof(kCacheMagic)];
  std::uint32_t version = 0, source_count = 0;
  if (!in.get_bytes(magic, sizeof(magic)) || std::memcmp(magic, kCacheMagic, sizeof(magic)) != 0) {
    return std::string("not a model cache file");
  }
  if (!in.get(version) || version != kCacheFormatVersion) {
    return "format version " + std::to_string(version) + ", this build's is " +
           std::to_string(kCacheFormatVersion);
  }
  if (!in.get(source_count) || source_count == 0 || source_count > kMaxCachedSources) {
    return std::string("bad source count");
  }
  CachedModel model;
  for (std::uint32_t i = 0; i < source_count; ++i) {
    ImportedSource source;
    std::uint32_t length = 0;
    if (!in.get(length) || length > kMaxCachedPathBytes) return std::string("bad source path");
    source.path.resize(length);
    if (!in.get_bytes(source.path.data(), length) || !in.get(source.bytes) ||
        !in.get(source.content_hash)) {
      return std::string("truncated");
    }
    model.sources.push_back(std::move(source));
  }
  if (model.sources.front().content_hash != model_hash) {
    return std::string("made from another file");
  }
  std::uint64_t vertex_count = 0, index_count = 0;
  if (!get_report(in, model.repair) || !in.get(vertex_count) || !in.get(index_count)) {
    return std::string("truncated");
  }
  // The counts must account for every byte left, before anything is allocated from them.
  if (vertex_count > in.left() / sizeof(Vertex) ||
      index_count > in.left() / sizeof(std::uint32_t) ||
      vertex_count * sizeof(Vertex) + index_count * sizeof(std::uint32_t) != in.left() ||
      index_count % 3 != 0 || index_count == 0) {
    return std::string("counts do not match its size");
  }
  model.mesh.vertices.resize(vertex_count);
  model.mesh.indices.resize(index_count);
  (void)in.get_bytes(model.mesh.vertices.data(), vertex_count * sizeof(Vertex));
  (void)in.get_bytes(model.mesh.indices.data(), index_count * sizeof(std::uint32_t));
  for (std::uint32_t index : model.mesh.indices) {
    if (index >= vertex_count) return std::string("an index past the vertices");
  }
  for (const Vertex& vertex : model.mesh.vertices) {
    for (int axis = 0; axis < 3; ++axis) {
      if (!std::isfinite(vertex.position_m[axis]) || !std::isfinite(vertex.normal[axis]) ||
          std::abs(vertex.position_m[axis]) > kMaxModelCoordinate) {
        return std::string("a vertex that is not finite");
      }
    }
  }
  return model;
}

}  // namespace hatchlight::scene
