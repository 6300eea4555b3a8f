#pragma once
// Model files for the tests, written from code into a temporary folder (the repository holds no
// model files), and the real meshes in ../shared/data/meshes when that folder is there.
#include <cstdint>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace hatchlight::test {

struct TestTriangles {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;
};

// A UV sphere: `rings` × `around` quads, the poles' rows as triangles; closed after welding
// (each seam and pole vertex is written once per use, as an exporter would).
inline TestTriangles uv_sphere(int rings, int around, float radius = 1.0f) {
  TestTriangles out;
  for (int r = 0; r <= rings; ++r) {
    for (int a = 0; a <= around; ++a) {
      const float theta = float(r) / float(rings) * 3.14159265f,
                  phi = float(a) / float(around) * 6.28318531f;
      out.positions.push_back(radius * glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                                 -std::sin(theta) * std::sin(phi)));
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int a = 0; a < around; ++a) {
      const std::uint32_t i = std::uint32_t(r * (around + 1) + a),
                          j = i + std::uint32_t(around) + 1;
      if (r != 0) out.indices.insert(out.indices.end(), {i, j, i + 1});
      if (r != rings - 1) out.indices.insert(out.indices.end(), {i + 1, j, j + 1});
    }
  }
  return out;
}

class TempFolder {
 public:
  TempFolder() {
    path_ = std::filesystem::temp_directory_path() /
            ("hatchlight-models-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code error;
    std::filesystem::remove_all(path_, error);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  static int& counter() {
    static int value = 0;
    return value;
  }
  std::filesystem::path path_;
};

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

template <class T>
void put(std::string& bytes, const T& value) {
  bytes.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

inline void write_ascii_stl(const std::string& path, const TestTriangles& mesh) {
  std::ofstream out(path);
  out << "solid test\n";
  for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const glm::vec3& p = mesh.positions[mesh.indices[i + k]];
      out << "   vertex " << p.x << " " << p.y << " " << p.z << "\n";
    }
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid test\n";
}

// `claimed`: the triangle count the header states (the real one unless a test lies).
inline void write_binary_stl(const std::string& path, const TestTriangles& mesh,
                             std::int64_t claimed = -1) {
  std::string bytes(80, ' ');
  put(bytes, std::uint32_t(claimed >= 0 ? claimed : std::int64_t(mesh.indices.size() / 3)));
  for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
    put(bytes, glm::vec3(0.0f));
    for (int k = 0; k < 3; ++k) put(bytes, mesh.positions[mesh.indices[i + k]]);
    put(bytes, std::uint16_t(0));
  }
  write_text(path, bytes);
}

enum class PlyFaces { Faces, TriangleStrips };

// ASCII or binary little-endian PLY; strips: one strip per triangle ("a b c -1"), which is how
// a strip with restarts reads.
inline void write_ply(const std::string& path, const TestTriangles& mesh, bool binary,
                      PlyFaces faces = PlyFaces::Faces, std::int64_t claimed_vertices = -1) {
  const std::size_t triangles = mesh.indices.size() / 3;
  std::string text = "ply\nformat " + std::string(binary ? "binary_little_endian" : "ascii") +
                     " 1.0\nelement vertex " +
                     std::to_string(claimed_vertices >= 0 ? claimed_vertices
                                                          : std::int64_t(mesh.positions.size())) +
                     "\nproperty float x\nproperty float y\nproperty float z\n";
  if (faces == PlyFaces::Faces) {
    text += "element face " + std::to_string(triangles) +
            "\nproperty list uchar int vertex_indices\nend_header\n";
  } else {
    text += "element tristrips 1\nproperty list int int vertex_indices\nend_header\n";
  }
  if (binary) {
    for (const glm::vec3& p : mesh.positions) put(text, p);
    if (faces == PlyFaces::Faces) {
      for (std::size_t t = 0; t < triangles; ++t) {
        put(text, std::uint8_t(3));
        for (int k = 0; k < 3; ++k) put(text, std::int32_t(mesh.indices[3 * t + k]));
      }
    } else {
      put(text, std::int32_t(triangles * 4));
      for (std::size_t t = 0; t < triangles; ++t) {
        for (int k = 0; k < 3; ++k) put(text, std::int32_t(mesh.indices[3 * t + k]));
        put(text, std::int32_t(-1));
      }
    }
  } else {
    for (const glm::vec3& p : mesh.positions) {
      text += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
    }
    if (faces == PlyFaces::Faces) {
      for (std::size_t t = 0; t < triangles; ++t) {
        text += "3 " + std::to_string(mesh.indices[3 * t]) + " " +
                std::to_string(mesh.indices[3 * t + 1]) + " " +
                std::to_string(mesh.indices[3 * t + 2]) + "\n";
      }
    } else {
      text += std::to_string(triangles * 4);
      for (std::size_t t = 0; t < triangles; ++t) {
        for (int k = 0; k < 3; ++k) text += " " + std::to_string(mesh.indices[3 * t + k]);
        text += " -1";
      }
      text += "\n";
    }
  }
  write_text(path, text);
}

// ../shared/data/meshes/NAME, or "" (and the test skips) when it is not there.
inline std::string shared_mesh(const std::string& name) {
  const std::filesystem::path path =
      std::filesystem::path(HATCHLIGHT_SHARED_DATA_DIR) / "meshes" / name;
  return std::filesystem::exists(path) ? path.string() : std::string();
}

#define HATCHLIGHT_SHARED_MESH_OR_SKIP(variable, name)                                        \
  const std::string variable = ::hatchlight::test::shared_mesh(name);                         \
  if (variable.empty()) {                                                                     \
    GTEST_SKIP() << "no " << name << " in " HATCHLIGHT_SHARED_DATA_DIR "/meshes (the shared " \
                 << "test meshes are not on this machine)";                                   \
  }

}  // namespace hatchlight::test
