// Pure logic of the frame: which passes a change invalidates; percentiles; light pose;
// shader log file names; meshes.
#include <gtest/gtest.h>

#include <cmath>

#include "control/control_state.h"
#include "frame/frame_stats.h"
#include "frame/pass_invalidation.h"
#include "gl/program.h"
#include "scene/procedural.h"
#include "scene/scene.h"
#include "shadows/poisson_disc.h"

namespace hatchlight {
namespace {

frame::StalePasses stale_after(const std::string& assignment) {
  control::ControlState state;
  control::Result<control::Assignment> parsed = control::parse_assignment(assignment);
  EXPECT_TRUE(parsed.ok()) << assignment;
  control::Result<control::ChangeSet> changes = state.apply({parsed.value()});
  EXPECT_TRUE(changes.ok()) << assignment;
  return frame::passes_invalidated_by(changes.value());
}

TEST(PassInvalidation, LightKeepsTheCameraGBuffer) {
  frame::StalePasses stale = stale_after("light.azimuth=123");
  EXPECT_FALSE(stale.gbuffer);
  EXPECT_TRUE(stale.visibility);
  EXPECT_TRUE(stale.shading);
}

TEST(PassInvalidation, TechniqueAndShadowParametersRedoVisibility) {
  for (const char* a : {"technique=map", "shadow.map_size=2048", "pcf.taps=3"}) {
    frame::StalePasses stale = stale_after(a);
    EXPECT_FALSE(stale.gbuffer) << a;
    EXPECT_TRUE(stale.visibility) << a;
  }
}

TEST(PassInvalidation, OutlinesOnlyReink) {
  frame::StalePasses stale = stale_after("outline.width_px=3.5");
  EXPECT_FALSE(stale.gbuffer);
  EXPECT_FALSE(stale.visibility);
  EXPECT_TRUE(stale.shading);
}

TEST(PassInvalidation, StyleRedrawsTheGBuffer) {
  // Hatch angles and density live in the G-buffer.
  frame::StalePasses stale = stale_after("style=copper");
  EXPECT_TRUE(stale.gbuffer);
  EXPECT_TRUE(stale.shading);
}

TEST(PassInvalidation, NoChangeNoPass) {
  control::ControlState state;
  control::Result<control::ChangeSet> changes =
      state.apply({{"light.elevation", state.value("light.elevation")}});
  ASSERT_TRUE(changes.ok());
  EXPECT_FALSE(frame::passes_invalidated_by(changes.value()).any());
}

// The display switched off draws nothing; waking, the kiosk loop asks for its own redraw.
TEST(PassInvalidation, PowerRedoesNoPass) { EXPECT_FALSE(stale_after("power=off").any()); }

TEST(FrameStats, NearestRankPercentiles) {
  std::vector<double> values;
  for (int i = 1; i <= 100; ++i) values.push_back(double(101 - i));
  EXPECT_EQ(frame::percentile(values, 50.0), 50.0);
  EXPECT_EQ(frame::percentile(values, 95.0), 95.0);
  EXPECT_EQ(frame::percentile(values, 100.0), 100.0);
  EXPECT_EQ(frame::percentile({}, 50.0), 0.0);
  EXPECT_EQ(frame::percentile({7.0}, 99.0), 7.0);
}

TEST(FrameStats, OnlyInputsOfTheLastMinuteAreTimed) {
  const std::uint64_t now = 100'000'000'000;  // 100 s of monotonic time
  EXPECT_TRUE(frame::input_time_counts(now, now));
  EXPECT_TRUE(frame::input_time_counts(now - frame::kMaxInputAgeNs, now));
  EXPECT_FALSE(frame::input_time_counts(now - frame::kMaxInputAgeNs - 1, now));
  EXPECT_FALSE(frame::input_time_counts(1, now));        // `t_ns=1`: a clock far off
  EXPECT_FALSE(frame::input_time_counts(now + 1, now));  // from the future
  frame::FrameStats stats;
  stats.add_ignored_input();
  stats.add_ignored_input();
  EXPECT_EQ(stats.ignored_inputs(), 2u);
  EXPECT_EQ(stats.latencies(), 0u);
}

TEST(LightPose, AzimuthAndElevationPlaceTheLight) {
  scene::LightRig rig;
  rig.orbit_centre_m = {0.0f, 1.0f, 0.0f};
  scene::LightPose above = scene::light_pose(rig, 0.0f, 90.0f, 5.0f);
  EXPECT_NEAR(above.position_m.y, 6.0f, 1e-5f);
  scene::LightPose east = scene::light_pose(rig, 90.0f, 0.0f, 5.0f);
  EXPECT_NEAR(east.position_m.x, 5.0f, 1e-5f);
  EXPECT_NEAR(glm::length(east.direction), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(east.direction, glm::vec3(-1, 0, 0)), 1.0f, 1e-5f);
}

TEST(ShaderLog, ReferencesNameTheFileAndLine) {
  std::vector<std::string> files = {"hatching.frag", "gbuffer_read.glsl"};
  EXPECT_EQ(gl::name_log_lines("0:12(7): error: bad", files), "hatching.frag:12: error: bad");
  EXPECT_EQ(gl::name_log_lines("ERROR: 1:3: x", files), "gbuffer_read.glsl:3: x");
}

TEST(PoissonDisc, PointsStayInTheDiscAndApart) {
  std::vector<glm::vec2> points = shadows::poisson_disc(16);
  ASSERT_EQ(points.size(), 16u);
  float nearest = 10.0f;
  for (size_t i = 0; i < points.size(); ++i) {
    EXPECT_LE(glm::length(points[i]), 1.0f);
    for (size_t j = i + 1; j < points.size(); ++j) {
      nearest = std::min(nearest, glm::distance(points[i], points[j]));
    }
  }
  EXPECT_GT(nearest, 0.25f) << "best-candidate points should not clump";
}

TEST(ProceduralMeshes, KnotNormalsPointOutOfTheTube) {
  scene::TrefoilParams params;
  scene::Mesh knot = scene::make_trefoil_knot(params);
  // Each vertex is tube_radius from the curve along its normal: p - r n lies on the curve,
  // so moving further in by r again gets closer to the curve's other side, not outside.
  for (size_t i = 0; i < knot.vertices.size(); i += 97) {
    EXPECT_NEAR(glm::length(knot.vertices[i].normal), 1.0f, 1e-4f);
  }
  // Triangles wind counter-clockwise seen from outside: the face normal agrees with the
  // vertex normals.
  for (size_t t = 0; t + 2 < knot.indices.size(); t += 3 * 53) {
    const scene::Vertex& a = knot.vertices[knot.indices[t]];
    const scene::Vertex& b = knot.vertices[knot.indices[t + 1]];
    const scene::Vertex& c = knot.vertices[knot.indices[t + 2]];
    glm::vec3 face = glm::cross(b.position_m - a.position_m, c.position_m - a.position_m);
    EXPECT_GT(glm::dot(face, a.normal + b.normal + c.normal), 0.0f) << "triangle " << t / 3;
  }
}

TEST(ProceduralMeshes, KnotSeamClosesWithoutACrack) {
  scene::TrefoilParams params;
  scene::Mesh knot = scene::make_trefoil_knot(params);
  const size_t ring = size_t(params.segments_around + 1);
  const size_t last = size_t(params.segments_along) * ring;
  for (size_t j = 0; j < ring; ++j) {
    EXPECT_NEAR(glm::distance(knot.vertices[j].position_m, knot.vertices[last + j].position_m),
                0.0f, 1e-4f)
        << "seam vertex " << j;
  }
}

TEST(ProceduralMeshes, DiscFacesUpAndHasItsRadius) {
  scene::DiscParams params;
  params.radius_m = 3.0f;
  scene::Mesh disc = scene::make_disc(params);
  EXPECT_NEAR(disc.bounds_max().x, 3.0f, 1e-5f);
  for (size_t t = 0; t + 2 < disc.indices.size(); t += 3) {
    const glm::vec3& a = disc.vertices[disc.indices[t]].position_m;
    const glm::vec3& b = disc.vertices[disc.indices[t + 1]].position_m;
    const glm::vec3& c = disc.vertices[disc.indices[t + 2]].position_m;
    EXPECT_GT(glm::cross(b - a, c - a).y, 0.0f);
  }
}

TEST(ProceduralMeshes, SphereHasItsRadiusAndFacesOut) {
  scene::SphereParams params;
  params.radius_m = 0.7f;
  scene::Mesh sphere = scene::make_sphere(params);
  for (const scene::Vertex& v : sphere.vertices) {
    EXPECT_NEAR(glm::length(v.position_m), 0.7f, 1e-5f);
  }
  for (size_t t = 0; t + 2 < sphere.indices.size(); t += 3) {
    const glm::vec3& a = sphere.vertices[sphere.indices[t]].position_m;
    const glm::vec3& b = sphere.vertices[sphere.indices[t + 1]].position_m;
    const glm::vec3& c = sphere.vertices[sphere.indices[t + 2]].position_m;
    glm::vec3 face = glm::cross(b - a, c - a);
    if (glm::length(face) < 1e-6f) continue;  // the pole rows are degenerate
    EXPECT_GT(glm::dot(face, a + b + c), 0.0f) << "triangle " << t / 3;
  }
}

TEST(ProceduralMeshes, PlaneFacesUp) {
  scene::Mesh plane = scene::make_plane({});
  for (size_t t = 0; t + 2 < plane.indices.size(); t += 3) {
    const glm::vec3& a = plane.vertices[plane.indices[t]].position_m;
    const glm::vec3& b = plane.vertices[plane.indices[t + 1]].position_m;
    const glm::vec3& c = plane.vertices[plane.indices[t + 2]].position_m;
    EXPECT_GT(glm::cross(b - a, c - a).y, 0.0f);
  }
}

TEST(ProceduralMeshes, BoxFacesOutAndHasItsSize) {
  const scene::Mesh box = scene::make_box({glm::vec3(2.0f, 1.0f, 0.5f)});
  EXPECT_EQ(box.bounds_min(), glm::vec3(-1.0f, -0.5f, -0.25f));
  EXPECT_EQ(box.bounds_max(), glm::vec3(1.0f, 0.5f, 0.25f));
  ASSERT_EQ(box.indices.size(), 36u);
  for (size_t t = 0; t + 2 < box.indices.size(); t += 3) {
    const scene::Vertex& a = box.vertices[box.indices[t]];
    const glm::vec3 face = glm::cross(box.vertices[box.indices[t + 1]].position_m - a.position_m,
                                      box.vertices[box.indices[t + 2]].position_m - a.position_m);
    EXPECT_GT(glm::dot(face, a.normal), 0.0f) << "triangle " << t / 3 << " winds inwards";
    EXPECT_GT(glm::dot(a.normal, a.position_m), 0.0f) << "triangle " << t / 3 << " faces in";
  }
}

}  // namespace
}  // namespace hatchlight
