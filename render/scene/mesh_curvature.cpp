#include "scene/mesh_curvature.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace hatchlight::scene {
namespace {

// The fallback's weight against a fully anisotropic vertex's principal direction: where a
// vertex is flat or umbilic its neighbours' form, when they have one, wins over it.
constexpr float kFallbackFieldWeight = 0.25f;
// Up within this angle of the normal: up's projection is unstable, x serves (sin^2 30 deg).
constexpr float kUpNearNormalSin2 = 0.25f;

// A tangent frame (u, v) with cross(u, v) = n.
std::pair<glm::vec3, glm::vec3> tangent_frame(const glm::vec3& n) {
  const glm::vec3 axis = std::abs(n.x) < 0.6f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  const glm::vec3 u = glm::normalize(glm::cross(axis, n));
  return {u, glm::cross(n, u)};
}

// Rusinkiewicz's rotate_coord_sys: the frame (u, v) turned about the axis that takes its normal
// onto `new_normal`.
std::pair<glm::vec3, glm::vec3> rotated_frame(glm::vec3 u, glm::vec3 v,
                                              const glm::vec3& new_normal) {
  const glm::vec3 old_normal = glm::cross(u, v);
  const float cos_angle = glm::dot(old_normal, new_normal);
  if (cos_angle <= -1.0f + 1e-6f) return {-u, -v};
  const glm::vec3 perp_old = new_normal - cos_angle * old_normal;
  const glm::vec3 dperp = (old_normal + new_normal) / (1.0f + cos_angle);
  u -= dperp * glm::dot(u, perp_old);
  v -= dperp * glm::dot(v, perp_old);
  return {u, v};
}

// A second fundamental form (ku, kuv, kv) in frame (old_u, old_v), expressed in (new_u, new_v).
glm::vec3 projected_form(const glm::vec3& old_u, const glm::vec3& old_v, const glm::vec3& form,
                         const glm::vec3& new_u, const glm::vec3& new_v) {
  const auto [ru, rv] = rotated_frame(new_u, new_v, glm::cross(old_u, old_v));
  const float u1 = glm::dot(ru, old_u), v1 = glm::dot(ru, old_v);
  const float u2 = glm::dot(rv, old_u), v2 = glm::dot(rv, old_v);
  return {form.x * u1 * u1 + form.y * 2.0f * u1 * v1 + form.z * v1 * v1,
          form.x * u1 * u2 + form.y * (u1 * v2 + u2 * v1) + form.z * v1 * v2,
          form.x * u2 * u2 + form.y * 2.0f * u2 * v2 + form.z * v2 * v2};
}

// Meyer et al.'s mixed Voronoi area of each corner (obtuse triangles split by halves and
// quarters, so the shares always sum to the area).
std::array<float, 3> corner_areas(const std::array<glm::vec3, 3>& p) {
  const float area = 0.5f * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
  std::array<float, 3> out{0.0f, 0.0f, 0.0f};
  if (area <= 0.0f) return out;
  std::array<float, 3> cot{};
  int obtuse = -1;
  for (int k = 0; k < 3; ++k) {
    const glm::vec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
    const float d = glm::dot(a, b);
    if (d < 0.0f) obtuse = k;
    cot[k] = d / (2.0f * area);
  }
  if (obtuse >= 0) {
    for (int k = 0; k < 3; ++k) out[k] = k == obtuse ? 0.5f * area : 0.25f * area;
    return out;
  }
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3, l = (k + 2) % 3;
    const float to_j = glm::dot(p[j] - p[k], p[j] - p[k]),
                to_l = glm::dot(p[l] - p[k], p[l] - p[k]);
    out[k] = 0.125f * (to_j * cot[l] + to_l * cot[j]);
  }
  return out;
}

// The face's second fundamental form in its frame (t, b): least squares over its three edges of
// II e = the normals' difference along e.
glm::vec3 face_form(const std::array<glm::vec3, 3>& p, const std::array<glm::vec3, 3>& n,
                    const glm::vec3& t, const glm::vec3& b) {
  double w00 = 0, w01 = 0, w22 = 0, m0 = 0, m1 = 0, m2 = 0;
  for (int j = 0; j < 3; ++j) {
    const int from = (j + 1) % 3, to = (j + 2) % 3;  // edge j is opposite corner j
    const glm::vec3 e = p[to] - p[from], dn = n[to] - n[from];
    const double u = glm::dot(e, t), v = glm::dot(e, b);
    const double dnu = glm::dot(dn, t), dnv = glm::dot(dn, b);
    w00 += u * u;
    w01 += u * v;
    w22 += v * v;
    m0 += dnu * u;
    m1 += dnu * v + dnv * u;
    m2 += dnv * v;
  }
  // [[w00, w01, 0], [w01, w00 + w22, w01], [0, w01, w22]] x = m (symmetric).
  const glm::dmat3 normal_matrix(w00, w01, 0.0, w01, w00 + w22, w01, 0.0, w01, w22);
  const double scale = w00 + w22;  // the determinant goes as its cube
  if (std::abs(glm::determinant(normal_matrix)) <= 1e-9 * scale * scale * scale) {
    return glm::vec3(0.0f);
  }
  return glm::vec3(glm::inverse(normal_matrix) * glm::dvec3(m0, m1, m2));
}

// A unit tangent `d` as a line in frame (u, v): its angle doubled.
glm::vec2 doubled(const glm::vec3& d, const glm::vec3& u, const glm::vec3& v) {
  const glm::vec2 in_plane(glm::dot(d, u), glm::dot(d, v));
  const float length_sq = glm::dot(in_plane, in_plane);
  if (length_sq <= 1e-12f) return glm::vec2(0.0f);
  return glm::vec2(in_plane.x * in_plane.x - in_plane.y * in_plane.y,
                   2.0f * in_plane.x * in_plane.y) /
         length_sq;
}

// The inverse: the unit tangent whose doubled angle is that of `line`.
glm::vec3 undoubled(const glm::vec2& line, const glm::vec3& u, const glm::vec3& v) {
  const float half = 0.5f * std::atan2(line.y, line.x);
  return std::cos(half) * u + std::sin(half) * v;
}

}  // namespace

PrincipalCurvatures estimate_principal_curvatures(const Mesh& mesh) {
  const std::size_t count = mesh.vertices.size();
  std::vector<std::pair<glm::vec3, glm::vec3>> frames(count);
  for (std::size_t i = 0; i < count; ++i) {
    const glm::vec3 n = mesh.vertices[i].normal;
    frames[i] = tangent_frame(glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0, 0, 1));
  }
  std::vector<glm::vec3> forms(count, glm::vec3(0.0f));
  std::vector<float> weights(count, 0.0f);
  for (std::size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
    std::array<glm::vec3, 3> p, n;
    for (int k = 0; k < 3; ++k) {
      p[k] = mesh.vertices[mesh.indices[f + k]].position_m;
      n[k] = mesh.vertices[mesh.indices[f + k]].normal;
    }
    const glm::vec3 face_normal = glm::cross(p[2] - p[1], p[0] - p[2]);
    const float edge_length = glm::length(p[2] - p[1]);
    if (glm::length(face_normal) <= 0.0f || edge_length <= 0.0f) continue;
    const glm::vec3 t = (p[2] - p[1]) / edge_length;
    const glm::vec3 b = glm::normalize(glm::cross(glm::normalize(face_normal), t));
    const glm::vec3 form = face_form(p, n, t, b);
    const std::array<float, 3> areas = corner_areas(p);
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = mesh.indices[f + k];
      forms[i] += areas[k] * projected_form(t, b, form, frames[i].first, frames[i].second);
      weights[i] += areas[k];
    }
  }
  PrincipalCurvatures out;
  out.major_per_m.resize(count, 0.0f);
  out.minor_per_m.resize(count, 0.0f);
  out.major_direction.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const glm::vec3 form = weights[i] > 0.0f ? forms[i] / weights[i] : glm::vec3(0.0f);
    const float mean = 0.5f * (form.x + form.z);
    const float radius = std::sqrt(0.25f * (form.x - form.z) * (form.x - form.z) + form.y * form.y);
    const float half = 0.5f * std::atan2(2.0f * form.y, form.x - form.z);  // the larger's angle
    glm::vec3 larger = std::cos(half) * frames[i].first + std::sin(half) * frames[i].second;
    float major = mean + radius, minor = mean - radius;
    if (std::abs(minor) > std::abs(major)) {
      std::swap(major, minor);
      larger = glm::cross(glm::cross(frames[i].first, frames[i].second), larger);
    }
    out.major_per_m[i] = major;
    out.minor_per_m[i] = minor;
    out.major_direction[i] = larger;
  }
  return out;
}

glm::vec3 fallback_hatch_direction(const glm::vec3& normal, const glm::vec3& up) {
  // Around the up axis, not along it: on a surface of revolution (a vase, the teapot's body) the
  // fallback then runs the way its curved parts' strokes do, so no switch shows between them.
  const glm::vec3 on_plane = up - normal * glm::dot(normal, up);
  if (glm::dot(on_plane, on_plane) >= kUpNearNormalSin2 * glm::dot(up, up)) {
    return glm::normalize(glm::cross(on_plane, normal));
  }
  const glm::vec3 side_seed =
      std::abs(up.x) < 0.9f * glm::length(up) ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
  const glm::vec3 side = glm::cross(glm::cross(up, side_seed), up);  // side_seed without up
  const glm::vec3 side_on_plane = side - normal * glm::dot(normal, side);
  const float length = glm::length(side_on_plane);
  return length > 0.0f ? side_on_plane / length : tangent_frame(normal).first;
}

std::vector<glm::vec3> hatch_direction_field(const Mesh& mesh,
                                             const PrincipalCurvatures& curvatures,
                                             const HatchFieldOptions& options) {
  const std::size_t count = mesh.vertices.size();
  std::vector<std::pair<glm::vec3, glm::vec3>> frames(count);
  std::vector<glm::vec3> fallback(count);
  Aabb box = Aabb::empty();
  for (std::size_t i = 0; i < count; ++i) {
    const glm::vec3 n = mesh.vertices[i].normal;
    const glm::vec3 unit = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0, 0, 1);
    frames[i] = tangent_frame(unit);
    fallback[i] = fallback_hatch_direction(unit, options.up);
    box.expand(mesh.vertices[i].position_m);
  }
  // The mesh's typical curvature: the median of |k1| over its area (a dense spout or handle
  // does not outvote a large body), at least that of a sphere the mesh's size, so a mostly flat
  // part's noise does not count as form.
  std::vector<std::pair<float, float>> magnitude_area(count, {0.0f, 0.0f});
  double total_area = 0.0;
  for (std::size_t i = 0; i < count; ++i)
    magnitude_area[i].first = std::abs(curvatures.major_per_m[i]);
  for (std::size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
    const glm::vec3& a = mesh.vertices[mesh.indices[f]].position_m;
    const float third = glm::length(glm::cross(mesh.vertices[mesh.indices[f + 1]].position_m - a,
                                               mesh.vertices[mesh.indices[f + 2]].position_m - a)) /
                        6.0f;
    for (int k = 0; k < 3; ++k) magnitude_area[mesh.indices[f + k]].second += third;
    total_area += 3.0 * third;
  }
  std::sort(magnitude_area.begin(), magnitude_area.end());
  float median_per_m = 0.0f;
  double below = 0.0;
  for (const auto& [magnitude, area] : magnitude_area) {
    below += area;
    median_per_m = magnitude;
    if (below >= 0.5 * total_area) break;
  }
  const float radius_m = count > 0 ? box.radius_m() : 0.0f;
  const float typical_per_m = std::max(median_per_m, radius_m > 0.0f ? 1.0f / radius_m : 1.0f);

  // Lines as doubled angles in each vertex's frame, kept with their strength (0 ... 1).
  std::vector<glm::vec3> direction(count);
  std::vector<float> strength(count);
  for (std::size_t i = 0; i < count; ++i) {
    // Relative to the vertex's own curvature where it bends more than is typical, so a small
    // tube (a handle, a leg) counts as much as a large one.
    const float major = std::abs(curvatures.major_per_m[i]);
    const float anisotropy =
        (major - std::abs(curvatures.minor_per_m[i])) / std::max(major, typical_per_m);
    const float form = glm::clamp(
        (anisotropy - options.flat_below) / (options.anisotropic_above - options.flat_below), 0.0f,
        1.0f);
    const auto& [u, v] = frames[i];
    const glm::vec2 line = form * doubled(curvatures.major_direction[i], u, v) +
                           (1.0f - form) * kFallbackFieldWeight * doubled(fallback[i], u, v);
    strength[i] = glm::length(line);
    direction[i] = strength[i] > 1e-6f ? undoubled(line, u, v) : fallback[i];
  }
  std::vector<glm::vec2> sum(count);
  std::vector<float> terms(count);
  std::vector<float> self_weight(count);
  for (std::size_t i = 0; i < count; ++i)
    self_weight[i] = 2.0f + options.self_weight_per_strength * strength[i];
  // Edge k of face f (corner k to corner k + 1): its neighbours' weight.
  std::vector<float> edge_weight(mesh.indices.size(), 1.0f);
  if (options.smoothing_sigma_share > 0.0f && radius_m > 0.0f) {
    const float sigma_m = options.smoothing_sigma_share * radius_m;
    for (std::size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
      for (int k = 0; k < 3; ++k) {
        const glm::vec3 d = mesh.vertices[mesh.indices[f + k]].position_m -
                            mesh.vertices[mesh.indices[f + (k + 1) % 3]].position_m;
        edge_weight[f + k] = std::exp(-0.5f * glm::dot(d, d) / (sigma_m * sigma_m));
      }
    }
  }
  for (int pass = 0; pass < options.smoothing_passes; ++pass) {
    for (std::size_t i = 0; i < count; ++i) {
      sum[i] =
          self_weight[i] * strength[i] * doubled(direction[i], frames[i].first, frames[i].second);
      terms[i] = self_weight[i];
    }
    for (std::size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t i = mesh.indices[f + k];
        for (int other = 1; other < 3; ++other) {
          const std::uint32_t j = mesh.indices[f + (k + other) % 3];
          // other 1: edge k (k, k + 1); other 2: edge k + 2 (k + 2, k).
          const float w = edge_weight[f + (other == 1 ? k : (k + 2) % 3)];
          sum[i] += w * strength[j] * doubled(direction[j], frames[i].first, frames[i].second);
          terms[i] += w;
        }
      }
    }
    for (std::size_t i = 0; i < count; ++i) {
      const glm::vec2 line = sum[i] / terms[i];
      strength[i] = glm::length(line);
      direction[i] =
          strength[i] > 1e-6f ? undoubled(line, frames[i].first, frames[i].second) : fallback[i];
    }
  }
  return direction;
}

std::vector<std::array<std::int32_t, 3>> triangle_neighbours(const Mesh& mesh) {
  const std::size_t triangles = mesh.indices.size() / 3;
  // (edge key, triangle * 3 + k), sorted: the two sides of an edge are neighbours in the list.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> edges;
  edges.reserve(triangles * 3);
  for (std::size_t t = 0; t < triangles; ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = mesh.indices[3 * t + k], b = mesh.indices[3 * t + (k + 1) % 3];
      edges.emplace_back(std::min(a, b) << 32 | std::max(a, b), std::uint32_t(3 * t + k));
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::array<std::int32_t, 3>> out(triangles, {-1, -1, -1});
  for (std::size_t run = 0; run < edges.size();) {
    std::size_t end = run + 1;
    while (end < edges.size() && edges[end].first == edges[run].first) ++end;
    if (end - run == 2) {
      const std::uint32_t x = edges[run].second, y = edges[run + 1].second;
      // Consistently wound neighbours run along the edge in opposite directions.
      const bool opposite = mesh.indices[x] != mesh.indices[y];
      if (opposite && x / 3 != y / 3) {
        out[x / 3][x % 3] = std::int32_t(y / 3);
        out[y / 3][y % 3] = std::int32_t(x / 3);
      }
    }
    run = end;
  }
  return out;
}

}  // namespace hatchlight::scene
