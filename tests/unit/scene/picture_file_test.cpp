// Pictures from PNG files (scene/picture_file.h): `sprite = "PATH.png"` keeps the file's alpha
// and `gobo = "PATH.png"` its luminance, rows turned v up; a missing, corrupt or oversized file
// is refused at its field with the path, and nothing of it is kept. The PNGs are written here
// with the project's writer.
#include "scene/picture_file.h"

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "image/image_files.h"
#include "model_test_files.h"
#include "scene/scene.h"

namespace hatchlight::scene {
namespace {

// RGBA rows bottom to top (the writer's order), `alpha(x, y)` and grey `level(x, y)`.
template <class Alpha, class Level>
void write_png(const std::string& path, int width, int height, Alpha alpha, Level level) {
  std::vector<std::uint8_t> rgba(std::size_t(width) * std::size_t(height) * 4);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* texel = &rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
      texel[0] = texel[1] = texel[2] = level(x, y);
      texel[3] = alpha(x, y);
    }
  }
  image::write_file_atomically(path, image::encode_png_rgba(rgba, width, height));
}

class PictureFiles : public ::testing::Test {
 protected:
  std::string scene(const std::string& sprite, const std::string& gobo = "window") {
    const std::string path = folder_.file("scene.toml");
    test::write_text(path, "[camera]\neye_m = [0, 1, 5]\n\n[projector]\ngobo = \"" + gobo +
                               "\"\n\n[[object]]\nmesh = \"billboard\"\nsprite = \"" + sprite +
                               "\"\n");
    return path;
  }
  std::string error_for(const std::string& path) {
    try {
      (void)load_scene_file(path);
    } catch (const SceneError& error) {
      return error.what();
    }
    return "(loaded)";
  }
  test::TempFolder folder_;
};

TEST_F(PictureFiles, ASpriteKeepsItsAlphaWithVUp) {
  // Opaque in the picture's top-left texel only (rows bottom to top: y = height - 1).
  write_png(
      folder_.file("corner.png"), 8, 4, [](int x, int y) { return x == 0 && y == 3 ? 255 : 0; },
      [](int, int) { return 0; });
  const Scene loaded = load_scene_file(scene("corner.png"));
  const SceneObject& billboard = loaded.objects.at(0);
  ASSERT_EQ(billboard.sprite, Sprite::Picture);
  ASSERT_TRUE(billboard.sprite_picture);
  EXPECT_EQ(billboard.sprite_picture->width_px, 8);
  EXPECT_EQ(billboard.sprite_picture->height_px, 4);
  EXPECT_TRUE(picture_covers(*billboard.sprite_picture, {0.05f, 0.95f}));
  EXPECT_FALSE(picture_covers(*billboard.sprite_picture, {0.05f, 0.05f}));
  EXPECT_FALSE(picture_covers(*billboard.sprite_picture, {0.95f, 0.95f}));
}

TEST_F(PictureFiles, AGoboKeepsItsLuminance) {
  write_png(
      folder_.file("half.png"), 16, 16, [](int, int) { return 255; },
      [](int x, int) { return x < 8 ? 255 : 0; });
  write_png(
      folder_.file("card.png"), 2, 2, [](int, int) { return 255; }, [](int, int) { return 0; });
  const Scene loaded = load_scene_file(scene("card.png", "half.png"));
  ASSERT_TRUE(loaded.projector && loaded.projector->gobo_picture);
  const Picture& slide = *loaded.projector->gobo_picture;
  EXPECT_EQ(slide.texels.at(0), 255);  // white: clear glass
  EXPECT_EQ(slide.texels.at(15), 0);   // black: opaque
}

TEST_F(PictureFiles, BadFilesAreRefusedAtTheirField) {
  test::write_text(folder_.file("text.png"), "not a png at all");
  write_png(
      folder_.file("wide.png"), kMaxPictureSidePx + 1, 1, [](int, int) { return 255; },
      [](int, int) { return 0; });
  write_png(
      folder_.file("good.png"), 64, 64, [](int, int) { return 255; }, [](int, int) { return 9; });
  std::string good = *image::read_whole_file(folder_.file("good.png"));
  test::write_text(folder_.file("cut.png"), good.substr(0, good.size() / 2));
  struct Case {
    std::string sprite, gobo, expected;
  };
  const std::string at_sprite = ":9: object[0].sprite: ", at_gobo = ":5: projector.gobo: ";
  for (const Case& c : std::vector<Case>{
           {"missing.png", "window", at_sprite + "missing.png: "},
           {"text.png", "window", at_sprite + "text.png: not a PNG file"},
           {"cut.png", "window", at_sprite + "cut.png: corrupt or truncated PNG data"},
           {"wide.png", "window", at_sprite + "wide.png: 4097 x 1 px; at most 4096 px a side"},
           {"good.png", "cut.png", at_gobo + "cut.png: corrupt or truncated PNG data"},
           {"good.png", "text.png", at_gobo + "text.png: not a PNG file"},
       }) {
    const std::string path = scene(c.sprite, c.gobo);
    EXPECT_EQ(error_for(path).rfind(path + c.expected, 0), 0u)
        << "expected '" << path + c.expected << "' in '" << error_for(path) << "'";
  }
}

}  // namespace
}  // namespace hatchlight::scene
