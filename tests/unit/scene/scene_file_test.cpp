// Scene files: the shipped ones load; every kind of mistake names file, line and field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "scene/scene.h"
#include "scene/scene_totals.h"

namespace hatchlight::scene {
namespace {

std::string write_scene(const std::string& text) {
  static int counter = 0;
  std::string path =
      (std::filesystem::temp_directory_path() /
       ("hatchlight_scene_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + ".toml"))
          .string();
  std::ofstream(path) << text;
  return path;
}

std::string load_error(const std::string& text) {
  std::string path = write_scene(text);
  try {
    load_scene_file(path);
  } catch (const SceneError& error) {
    std::string message = error.what();
    EXPECT_EQ(message.rfind(path + ":", 0), 0u) << "error must start with the file: " << message;
    return message.substr(path.size());
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

const std::string kMinimal = "[camera]\neye_m = [0, 2, 5]\n[[object]]\nmesh = \"disc\"\n";

const std::string kTriangles = "[camera]\neye_m = [0, 2, 5]\n[[object]]\nmesh = \"triangles\"\n";

TEST(SceneFile, TrianglesAreTakenAsWritten) {
  // A quad, a zero-area triangle (repeated index) and the quad's first triangle again.
  Scene scene = load_scene_file(
      write_scene(kTriangles + "vertices_m = [[0, 0, 0], [1, 0, 0], [1, 0, -1], [0, 0, -1]]\n"
                               "triangles = [[0, 1, 2], [0, 2, 3], [0, 0, 1], [0, 1, 2]]\n"));
  const Mesh& mesh = scene.objects.at(0).mesh;
  ASSERT_EQ(mesh.indices.size(), 12u);
  ASSERT_EQ(mesh.vertices.size(), 12u);  // flat: three vertices of its own per triangle
  for (const Vertex& v : mesh.vertices) {
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
    EXPECT_TRUE(std::isfinite(v.hatch_uv.x) && std::isfinite(v.hatch_uv.y));
  }
  EXPECT_NEAR(mesh.vertices[0].normal.y, 1.0f, 1e-6f);  // counter-clockwise from above
  EXPECT_EQ(mesh.vertices[9].position_m, mesh.vertices[0].position_m);
}

TEST(SceneFile, DefaultExhibitLoads) {
  Scene scene = load_scene_file(resolve_scene_path("default"));
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(scene.objects[0].name, "knot");
  EXPECT_TRUE(scene.objects[0].casts_shadow);
  EXPECT_FALSE(scene.objects[1].casts_shadow);
  EXPECT_GT(scene.objects[0].mesh.indices.size(), 3000u);
  EXPECT_FALSE(scene.initial_controls.empty());
}

TEST(SceneFile, MinimalSceneGetsDefaults) {
  Scene scene = load_scene_file(write_scene(kMinimal));
  EXPECT_EQ(scene.light.type, LightType::Point);
  EXPECT_FLOAT_EQ(scene.camera.fov_y_deg, 40.0f);
}

TEST(SceneFile, ErrorsNameLineAndField) {
  struct Case {
    std::string text;
    std::string expected;  // after "PATH"
  };
  const Case cases[] = {
      {"[camera]\neye_m = [0, 2]\n[[object]]\nmesh = \"disc\"\n",
       ":2: camera.eye_m: expected [x, y, z]"},
      {"[camera]\nfov_y_deg = 500\n[[object]]\nmesh = \"disc\"\n", ":2: camera.fov_y_deg: must be"},
      {"[camera]\nfov = 40\n[[object]]\nmesh = \"disc\"\n", ":2: camera.fov: unknown field"},
      {kMinimal + "radius_m = -1\n", ":5: object[0].radius_m: must be"},
      {kMinimal + "[[object]]\nmesh = \"teapot\"\n", ":6: object[1].mesh: expected"},
      {kMinimal + "[controls]\n\"light.azimuth\" = 400\n", ":6: controls.light.azimuth:"},
      {kMinimal + "[controls]\n\"light.colour\" = 1\n",
       ":6: controls.light.colour: unknown control key"},
      {kMinimal + "[light]\ntype = \"torch\"\n", ":6: light.type: expected"},
      {kMinimal + "[light]\ntype = \"spot\"\ncone_deg = 150\n", ":7: light.cone_deg: must be"},
      {kMinimal + "[light]\ntype = \"point\"\ncone_deg = 30\n",
       ":7: light.cone_deg: unknown field"},
      {kMinimal + "[light]\narea_shape = \"ring\"\n", ":6: light.area_shape: expected"},
      {kMinimal + "[light]\narea_shape = \"rectangle\"\narea_aspect = 50\n",
       ":7: light.area_aspect: must be"},
      {"[camera]\neye_m = [0, 2, 5\n", ":2:"},  // TOML syntax error
      {"[camera]\neye_m = [0, 2, 5]\n", ": object: a scene needs at least one [[object]]"},
      {"[camera]\neye_m = [0, 0, 0]\ntarget_m = [0, 0, 0]\n[[object]]\nmesh = \"disc\"\n",
       ":3: camera.target_m: must differ from eye_m"},
      {"[camera]\neye_m = [0, 0, 0]\n[[object]]\nmesh = \"disc\"\n",  // target_m's default
       ":2: camera.target_m: must differ from eye_m"},
      {"[camera]\nfar_m = 1\nnear_m = 2\n[[object]]\nmesh = \"disc\"\n",
       ":2: camera.far_m: must be greater than near_m"},
      {"[camera]\nnear_m = 2e4\n[[object]]\nmesh = \"disc\"\n",
       ":2: camera.far_m: must be greater than near_m"},
      {kMinimal + "colour = 3\n", ":5: object[0].colour: unknown field"},
      {kMinimal + "[[object]]\nmesh = \"box\"\nsize_m = [1, 0, 1]\n",
       ":7: object[1].size_m: every edge length"},
      {kMinimal + "real = \"yes\"\n", ":5: object[0].real: expected true or false"},
      {kMinimal + "[mixed]\nframes_per_s = 30\n",
       ": mixed.plate: expected \"camera\", a video file"},
      {kMinimal + "[mixed]\nplate = \"a.mp4\"\nfps = 30\n", ":7: mixed.fps: unknown field"},
      {kMinimal + "[mixed]\nplate = \"a.mp4\"\nwidth_px = 640\n",
       ":7: mixed.width_px: unknown field"},
      {kMinimal + "[mixed]\nplate = \"camera\"\nwidth_px = 8\n",
       ":7: mixed.width_px: expected an integer"},
      {kMinimal + "[mixed]\nplate = \"a.mp4\"\nframes_per_s = 0\n",
       ":7: mixed.frames_per_s: must be"},
      {kTriangles + "vertices_m = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\ntriangles = [[0, 1, 3]]\n",
       ":6: object[0].triangles: indices must be integers in [0, 2]"},
      {kTriangles + "vertices_m = [[0, 0, 0], [1, 0, nan], [0, 1, 0]]\ntriangles = [[0, 1, 2]]\n",
       ":5: object[0].vertices_m: components must be finite"},
      {kTriangles + "vertices_m = []\ntriangles = [[0, 1, 2]]\n",
       ":5: object[0].vertices_m: expected 1 to"},
      {kTriangles + "vertices_m = [[0, 0, 0]]\ntriangles = [[0, 0]]\n",
       ":6: object[0].triangles: expected [i, j, k]"},
      {kTriangles + "vertices_m = [[0, 0, 0]]\n", ": object[0].triangles: expected 1 to"},
      {kMinimal + "[[object]]\nmesh = \"billboard\"\nsprite = \"cloud\"\n",
       ":7: object[1].sprite: expected"},
      {kMinimal + "[[object]]\nmesh = \"billboard\"\nfacing = \"light\"\n",
       ":7: object[1].facing: expected"},
      {kMinimal + "[[object]]\nmesh = \"billboard\"\naxis = [0, 0, 0]\n",
       ":7: object[1].axis: must not be zero"},
      {"[camera]\neye_m = [0, 5, 0]\ntarget_m = [0, 0, 0]\n[[object]]\nmesh = \"disc\"\n",
       "camera.up: must not be parallel to the view direction"},
      {kMinimal + "[projector]\ngobo = \"moon\"\n",
       ":6: projector.gobo: expected \"window\", \"stripes\" or \"PATH.png\""},
      {kMinimal + "[projector]\nfov_y_deg = 170\n", ":6: projector.fov_y_deg: must be"},
      {kMinimal + "[projector]\nlens = 1\n", ":6: projector.lens: unknown field"},
      {kMinimal + "[projector]\nposition_m = [0, 5, 0]\ntarget_m = [0, 0, 0]\n",
       ":5: projector.up: must not be parallel to the projector's aim"},
  };
  for (const Case& c : cases) {
    std::string error = load_error(c.text);
    EXPECT_NE(error.find(c.expected), std::string::npos)
        << "expected '" << c.expected << "' in '" << error << "'";
  }
}

// The G-buffer's 8-bit object id holds 255 objects; the 256th is refused at its own table.
TEST(SceneFile, MirrorsAreReadOnPlanesDiscsAndBoxes) {
  const std::string floor = "[camera]\neye_m = [0, 2, 5]\n[[object]]\nmesh = \"plane\"\n";
  Scene scene = load_scene_file(write_scene(floor + "reflect = 0.75\n"));
  EXPECT_FLOAT_EQ(scene.objects.at(0).reflect, 0.75f);
  EXPECT_EQ(scene.objects.at(0).mirror_faces.size(), 1u);
  EXPECT_EQ(load_scene_file(write_scene(floor)).objects.at(0).reflect, 0.0f);
  const std::string box = "[[object]]\nmesh = \"box\"\nreflect = 1\n";
  EXPECT_EQ(load_scene_file(write_scene(kMinimal + "reflect = 0.5\n" + box))
                .objects.at(1)
                .mirror_faces.size(),
            6u);

  EXPECT_EQ(load_error(floor + "reflect = 1.5\n"),
            ":5: object[0].reflect: must be a number in [0, 1]");
  EXPECT_EQ(load_error(floor + "reflect = -0.1\n"),
            ":5: object[0].reflect: must be a number in [0, 1]");
  EXPECT_EQ(load_error(kMinimal + "[[object]]\nmesh = \"sphere\"\nreflect = 0.5\n"),
            ":7: object[1].reflect: only a plane, disc or box can be a mirror (this object is a "
            "\"sphere\")");
  // A box seen from a corner shows 3 faces: two such boxes are 6 planes, over the limit of 4.
  const std::string corner_box =
      "[[object]]\nmesh = \"box\"\nreflect = 1\ntranslate_m = [0, 0, 0]\n";
  const std::string seen_from_corner = "[camera]\neye_m = [5, 5, 5]\n";
  EXPECT_EQ(load_error(seen_from_corner + corner_box + corner_box)
                .rfind(":9: object[1].reflect: at most 4 mirror planes facing the camera", 0),
            0u);
  // Faces the camera sees the back of do not count.
  EXPECT_NO_THROW(load_scene_file(
      write_scene(seen_from_corner + corner_box + "[[object]]\nmesh = \"plane\"\nreflect = 1\n" +
                  "[[object]]\nmesh = \"plane\"\nreflect = 1\ntranslate_m = [0, 9, 0]\n")));
}

TEST(SceneFile, HoldsAtMostAsManyObjectsAsTheGBufferHasIds) {
  std::string text = "[camera]\neye_m = [0, 2, 5]\n";  // 2 lines, then 3 per object
  auto add_objects = [&](std::size_t count) {
    for (std::size_t i = 0; i < count; ++i)
      text += "[[object]]\nmesh = \"disc\"\nsegments_around = 3\n";
  };
  add_objects(kMaxSceneObjects);
  EXPECT_EQ(load_scene_file(write_scene(text)).objects.size(), kMaxSceneObjects);
  add_objects(1);
  const std::string first_refused_line = std::to_string(2 + 3 * kMaxSceneObjects + 1);
  EXPECT_NE(
      load_error(text).find(":" + first_refused_line + ": object: at most 255 [[object]] tables"),
      std::string::npos)
      << load_error(text);
}

// The finest sphere a field allows is the whole scene's triangle budget: it loads, and any
// object more is refused at the line of the field that sized it, before its mesh is made.
TEST(SceneFile, TotalsAcrossObjectsAreCheckedAtTheFieldThatPassesThem) {
  const std::string finest =
      "[camera]\neye_m = [0, 2, 5]\n[[object]]\nmesh = \"sphere\"\nsegments_around = 1024\n"
      "rings = 512\n";
  EXPECT_EQ(size_of(load_scene_file(write_scene(finest)).objects.at(0).mesh).triangles,
            kMaxSceneTriangles);
  EXPECT_NE(load_error(finest + "[[object]]\nmesh = \"sphere\"\nsegments_around = 3\nrings = 2\n")
                .find(":10: object[1].rings: the scene would have 1 048 588 triangles; at most "
                      "1 048 576 across all objects (object[1] sphere: 12)"),
            std::string::npos);
  // Left at its defaults: the table's own line.
  EXPECT_NE(load_error(finest + "[[object]]\nmesh = \"plane\"\n")
                .find(":7: object[1].divisions: the scene would have 1 048 704 triangles"),
            std::string::npos);
  EXPECT_NE(load_error(finest + "[[object]]\nmesh = \"box\"\n").find(":8: object[1].mesh: "),
            std::string::npos);
  // One object's own fields never allow more than the scene's totals.
  EXPECT_NE(load_error("[camera]\neye_m = [0, 2, 5]\n[[object]]\nmesh = \"sphere\"\nrings = 513\n")
                .find(":5: object[0].rings: expected an integer"),
            std::string::npos);
}

TEST(SceneFile, MixedRealitySceneHasRealObjectsAndAPlate) {
  Scene scene = load_scene_file(resolve_scene_path("mixed/tabletop"));
  ASSERT_TRUE(scene.plate);
  const std::filesystem::path plate(scene.plate->path);
  EXPECT_TRUE(plate.is_absolute() || plate.parent_path().parent_path() ==
                                         std::filesystem::path(scene.source_path).parent_path());
  EXPECT_EQ(plate.filename(), "frame-%04d.png");
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_TRUE(scene.objects[0].real);
  EXPECT_EQ(scene.objects[0].material, "table");  // defaults to the name
  EXPECT_TRUE(scene.objects[1].real);
  EXPECT_EQ(scene.objects[1].material, "cardboard");
  EXPECT_FALSE(scene.objects[2].real);
  EXPECT_EQ(scene.objects[1].mesh.indices.size(), 36u);  // a box: 6 faces, 2 triangles each

  Scene live = load_scene_file(
      write_scene(kMinimal + "[mixed]\nplate = \"camera\"\nwidth_px = 1280\nheight_px = 720\n"));
  ASSERT_TRUE(live.plate && live.plate->camera);
  EXPECT_EQ(*live.plate->camera, glm::ivec2(1280, 720));
}

// These used to read as empty: "camera: missing table [camera]".
TEST(SceneFile, ADirectoryOrDeviceIsRefusedByItsKind) {
  for (const auto& [path, kind] :
       {std::pair<std::string, std::string>{std::filesystem::temp_directory_path().string(),
                                            "a directory"},
        {"/dev/zero", "a character device"}}) {
    try {
      load_scene_file(path);
      ADD_FAILURE() << path << " loaded";
    } catch (const SceneError& error) {
      EXPECT_EQ(std::string(error.what()), path + ": is " + kind + ", not a file");
    }
  }
}

TEST(SceneFile, UnknownSceneNameSaysWhereItLooked) {
  try {
    resolve_scene_path("no-such-exhibit");
    FAIL();
  } catch (const SceneError& error) {
    EXPECT_NE(std::string(error.what()).find("scenes/no-such-exhibit.toml"), std::string::npos);
  }
}

}  // namespace
}  // namespace hatchlight::scene
