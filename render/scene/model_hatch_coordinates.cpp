#include "scene/model_hatch_coordinates.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "scene/mesh_curvature.h"

namespace hatchlight::scene {
namespace {

constexpr std::int32_t kNoChart = -1;

glm::vec2 perpendicular(const glm::vec2& v) { return {-v.y, v.x}; }

struct Face {
  glm::vec3 normal{0.0f};             // unit, or 0 for a degenerate triangle
  glm::vec3 field{1.0f, 0.0f, 0.0f};  // unit, in the face's plane
  float area_m2 = 0.0f;
};

// The face's normal and its field: the line its corners' field directions average to.
Face face_of(const Mesh& mesh, std::size_t t, const std::vector<glm::vec3>& field) {
  Face face;
  const glm::vec3 &a = mesh.vertices[mesh.indices[3 * t]].position_m,
                  &b = mesh.vertices[mesh.indices[3 * t + 1]].position_m,
                  &c = mesh.vertices[mesh.indices[3 * t + 2]].position_m;
  const glm::vec3 cross = glm::cross(b - a, c - a);
  const float area2 = glm::length(cross), edge = glm::length(b - a);
  if (area2 <= 0.0f || edge <= 0.0f) return face;
  face.normal = cross / area2;
  face.area_m2 = 0.5f * area2;
  const glm::vec3 u = (b - a) / edge, v = glm::cross(face.normal, u);
  glm::vec2 line(0.0f);
  for (int k = 0; k < 3; ++k) {
    const glm::vec3& d = field[mesh.indices[3 * t + k]];
    const glm::vec2 in_plane(glm::dot(d, u), glm::dot(d, v));
    const float length_sq = glm::dot(in_plane, in_plane);
    if (length_sq <= 1e-12f) continue;
    line += glm::vec2(in_plane.x * in_plane.x - in_plane.y * in_plane.y,
                      2.0f * in_plane.x * in_plane.y) /
            length_sq;
  }
  const float half = glm::dot(line, line) > 0.0f ? 0.5f * std::atan2(line.y, line.x) : 0.0f;
  face.field = std::cos(half) * u + std::sin(half) * v;
  return face;
}

// Where a chart's u should point: its triangles' field angles from the seed's (each within the
// turn allowed, so a plain mean is the line's), weighted by area, turned no further than keeps
// every triangle within that turn of u.
class ChartTurn {
 public:
  void add(float angle_rad, float area) {
    weighted_ += double(angle_rad) * double(area);
    area_ += double(area);
    lowest_rad_ = std::min(lowest_rad_, angle_rad);
    highest_rad_ = std::max(highest_rad_, angle_rad);
  }
  float angle(float max_turn_rad) const {
    if (area_ <= 0.0) return 0.0f;
    // min over max, not std::clamp: rounding may cross the bounds when the spread is the whole
    // 2 x max_turn_rad.
    return std::min(std::max(float(weighted_ / area_), highest_rad_ - max_turn_rad),
                    lowest_rad_ + max_turn_rad);
  }

 private:
  double weighted_ = 0.0, area_ = 0.0;
  float lowest_rad_ = 0.0f, highest_rad_ = 0.0f;  // the seed's is 0
};

// One chart grown at a time; per-vertex state is stamped with the chart that wrote it.
class ChartGrower {
 public:
  ChartGrower(Mesh& mesh, const std::vector<glm::vec3>& field)
      : mesh_(mesh),
        neighbours_(triangle_neighbours(mesh)),
        chart_of_(mesh.indices.size() / 3, kNoChart),
        stamp_(mesh.vertices.size(), kNoChart),
        place_(mesh.vertices.size()),
        copy_(mesh.vertices.size()),
        used_(mesh.vertices.size(), false),
        cos_max_turn_(std::cos(glm::radians(kMaxFieldTurnDeg))),
        max_turn_rad_(glm::radians(kMaxFieldTurnDeg)) {
    faces_.reserve(chart_of_.size());
    for (std::size_t t = 0; t < chart_of_.size(); ++t) faces_.push_back(face_of(mesh, t, field));
  }

  HatchChartReport grow_all(float strokes_per_m) {
    HatchChartReport report;
    report.triangles = chart_of_.size();
    for (std::size_t seed = 0; seed < chart_of_.size(); ++seed) {
      if (chart_of_[seed] != kNoChart) continue;
      grow(std::int32_t(report.charts++), seed);
      assign(strokes_per_m);
    }
    for (std::size_t t = 0; t < chart_of_.size(); ++t) {
      const glm::vec3& a = mesh_.vertices[mesh_.indices[3 * t]].position_m;
      report.surface_m2 +=
          0.5 *
          double(glm::length(glm::cross(mesh_.vertices[mesh_.indices[3 * t + 1]].position_m - a,
                                        mesh_.vertices[mesh_.indices[3 * t + 2]].position_m - a)));
      for (int k = 0; k < 3; ++k) {
        const std::int32_t other = neighbours_[t][k];
        if (other < 0 || chart_of_[std::size_t(other)] == chart_of_[t]) continue;
        const glm::vec3& from = mesh_.vertices[mesh_.indices[3 * t + k]].position_m;
        const glm::vec3& to = mesh_.vertices[mesh_.indices[3 * t + (k + 1) % 3]].position_m;
        report.seam_length_m += 0.5 * double(glm::length(to - from));  // seen from both sides
      }
    }
    return report;
  }

 private:
  std::uint32_t corner(std::size_t t, int k) const { return mesh_.indices[3 * t + std::size_t(k)]; }

  void place(std::uint32_t vertex, const glm::vec2& at) {
    stamp_[vertex] = chart_;
    place_[vertex] = at;
    vertices_.push_back(vertex);
  }

  void grow(std::int32_t chart, std::size_t seed) {
    chart_ = chart;
    triangles_.clear();
    vertices_.clear();
    const Face& face = faces_[seed];
    // u along the seed's field, v completing a frame whose normal is the face's: the chart keeps
    // the triangles' winding. Its coordinates are the projection of the positions themselves
    // (the mesh's origin), not of their offsets from the seed: each chart starts where its
    // place on the model falls in the tile, so the charts together show all of it
    // (model_hatch_coordinates.h).
    const glm::vec3 u = face.field;
    const glm::vec3 v =
        glm::length(face.normal) > 0.0f ? glm::cross(face.normal, u) : glm::vec3(0.0f, 1.0f, 0.0f);
    for (int k = 0; k < 3; ++k) {
      const glm::vec3& p = mesh_.vertices[corner(seed, k)].position_m;
      place(corner(seed, k), {glm::dot(p, u), glm::dot(p, v)});
    }
    chart_of_[seed] = chart;
    triangles_.push_back(seed);
    turn_ = ChartTurn{};
    turn_.add(0.0f, face.area_m2);
    for (std::size_t next = 0; next < triangles_.size(); ++next) {
      const std::size_t t = triangles_[next];
      for (int k = 0; k < 3; ++k) {
        const std::int32_t other = neighbours_[t][k];
        if (other < 0 || chart_of_[std::size_t(other)] != kNoChart) continue;
        if (try_unfold(std::size_t(other), corner(t, k), corner(t, (k + 1) % 3))) {
          chart_of_[std::size_t(other)] = chart;
          triangles_.push_back(std::size_t(other));
        }
      }
    }
  }

  // Triangle t across the chart's edge a -> b (t runs it b -> a): placed, or false.
  bool try_unfold(std::size_t t, std::uint32_t a, std::uint32_t b) {
    std::uint32_t c = corner(t, 0);
    for (int k = 0; k < 3; ++k) {
      if (corner(t, k) != a && corner(t, k) != b) c = corner(t, k);
    }
    const glm::vec3 &pa = mesh_.vertices[a].position_m, &pb = mesh_.vertices[b].position_m,
                    &pc = mesh_.vertices[c].position_m;
    const glm::vec2 A = place_[a], B = place_[b];
    const float edge_3d = glm::length(pa - pb), edge_2d = glm::length(A - B);
    if (edge_3d <= 0.0f || edge_2d <= 0.0f) return false;
    // t is (b, a, c) counter-clockwise: c lies left of b -> a, in 3D and in the chart.
    const glm::vec3 e3 = (pa - pb) / edge_3d;
    const float along = glm::dot(pc - pb, e3);
    const glm::vec3 off_edge = pc - pb - along * e3;
    const float across = glm::length(off_edge);
    const glm::vec2 e2 = (A - B) / edge_2d, side2 = perpendicular(e2);
    const glm::vec2 C = B + along * e2 + across * side2;
    const float shortest = std::min({edge_3d, glm::length(pc - pa), glm::length(pc - pb)});
    if (stamp_[c] == chart_ && glm::length(place_[c] - C) > kVertexMismatchShare * shortest) {
      return false;
    }
    // The field of t in the chart: its components along the edge and off it, unfolded.
    const Face& face = faces_[t];
    const glm::vec3 side3 = across > 0.0f ? off_edge / across : glm::vec3(0.0f);
    const glm::vec2 field = glm::dot(face.field, e3) * e2 + glm::dot(face.field, side3) * side2;
    const float length = glm::length(field);
    if (length <= 0.0f || std::abs(field.x) < cos_max_turn_ * length) return false;
    if (stamp_[c] != chart_) place(c, C);
    turn_.add(std::atan(field.y / field.x), face.area_m2);
    return true;
  }

  // The chart's vertices get their coordinates: the first chart to use a vertex takes it, a
  // later one a copy.
  void assign(float strokes_per_m) {
    const float angle = turn_.angle(max_turn_rad_);
    const float c = std::cos(angle), s = std::sin(angle);
    const glm::mat2 turn(c, -s, s, c);  // by -angle: the chart's mean field onto +u
    for (std::uint32_t vertex : vertices_) {
      std::uint32_t index = vertex;
      if (used_[vertex]) {
        index = std::uint32_t(mesh_.vertices.size());
        mesh_.vertices.push_back(mesh_.vertices[vertex]);
      }
      used_[vertex] = true;
      copy_[vertex] = index;
      mesh_.vertices[index].hatch_uv = (turn * place_[vertex]) * strokes_per_m;
    }
    for (std::size_t t : triangles_) {
      for (std::size_t k = 0; k < 3; ++k) {
        mesh_.indices[3 * t + k] = copy_[mesh_.indices[3 * t + k]];
      }
    }
  }

  Mesh& mesh_;
  std::vector<std::array<std::int32_t, 3>> neighbours_;
  std::vector<Face> faces_;
  std::vector<std::int32_t> chart_of_;
  std::vector<std::int32_t> stamp_;  // the chart that placed the vertex
  std::vector<glm::vec2> place_;     // metres in that chart's plane
  std::vector<std::uint32_t> copy_;  // the vertex's index in the chart being assigned
  std::vector<bool> used_;
  float cos_max_turn_;
  float max_turn_rad_;
  std::int32_t chart_ = kNoChart;
  std::vector<std::size_t> triangles_;
  std::vector<std::uint32_t> vertices_;
  ChartTurn turn_;
};

}  // namespace

HatchChartReport assign_hatch_coordinates(Mesh& mesh, float strokes_per_m, const glm::vec3& up) {
  HatchFieldOptions options;
  options.up = up;
  const std::vector<glm::vec3> field =
      hatch_direction_field(mesh, estimate_principal_curvatures(mesh), options);
  ChartGrower grower(mesh, field);
  return grower.grow_all(strokes_per_m);
}

glm::vec3 hatch_u_direction(const Vertex& a, const Vertex& b, const Vertex& c) {
  const glm::vec3 e1 = b.position_m - a.position_m, e2 = c.position_m - a.position_m;
  const glm::vec2 d1 = b.hatch_uv - a.hatch_uv, d2 = c.hatch_uv - a.hatch_uv;
  const float det = d1.x * d2.y - d1.y * d2.x;
  if (det == 0.0f) return glm::vec3(0.0f);
  return (e1 * d2.y - e2 * d1.y) / det;
}

}  // namespace hatchlight::scene
