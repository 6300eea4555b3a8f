// The one TOML reader: types, ranges, unknown fields, and errors naming file, line and field.
#include "control/util/toml_reader.h"

#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace hatchlight::util {
namespace {

// The SourceError that `read` throws, or one saying that it threw none.
template <class Read>
SourceError error_of(Read read) {
  try {
    read();
  } catch (const SourceError& error) {
    return error;
  }
  return {"", 0, "", "no error"};
}

class TomlReaderTest : public ::testing::Test {
 protected:
  // A reader of [box] in `text`, as the daemon or a scene words its errors.
  TomlReader box(const std::string& text, const Wording& wording = kDaemonWording) {
    root_ = parse_toml(text, "f.toml");
    return TomlReader("f.toml", "box", *root_["box"].as_table(), wording);
  }
  toml::table root_;
};

TEST_F(TomlReaderTest, ReadsPresentFieldsAndLeavesAbsentOnes) {
  const TomlReader reader = box("[box]\nwidth_m = 2\nlabel = \"a\"\nlit = true\ncount = 3\n");
  double width_m = 0.0, depth_m = 7.0;
  std::string label;
  bool lit = false;
  int count = 0;
  EXPECT_TRUE(reader.number("width_m", Range<double>{0.0, 10.0}, width_m));  // an integer converts
  EXPECT_FALSE(reader.number("depth_m", Range<double>{0.0, 10.0}, depth_m));
  EXPECT_TRUE(reader.text("label", label));
  EXPECT_TRUE(reader.boolean("lit", lit));
  EXPECT_TRUE(reader.integer("count", Range<int>{0, 5}, count));
  EXPECT_EQ(width_m, 2.0);
  EXPECT_EQ(depth_m, 7.0);
  EXPECT_EQ(label, "a");
  EXPECT_TRUE(lit);
  EXPECT_EQ(count, 3);
  reader.reject_unknown();
}

TEST_F(TomlReaderTest, ErrorNamesFileLineAndDottedField) {
  const TomlReader reader = box("\n[box]\n\nwidth_m = 20\n");
  double width_m = 0.0;
  const SourceError error = error_of([&] {
    reader.number("width_m", Range<double>{0.0, 10.0}, width_m);
  });
  EXPECT_EQ(error.file, "f.toml");
  EXPECT_EQ(error.line, 4);
  EXPECT_EQ(error.field, "box.width_m");
  EXPECT_EQ(error.describe(), "f.toml:4: box.width_m: must be a number in [0, 10]");
}

TEST_F(TomlReaderTest, BoundsAreInclusiveUnlessTheMinimumIsOpen) {
  const TomlReader reader = box("[box]\nlow = 0\nhigh = 10\nnan = nan\nbig = 11\n");
  double value = 0.0;
  EXPECT_NO_THROW(reader.number("low", Range<double>{0.0, 10.0}, value));
  EXPECT_NO_THROW(reader.number("high", Range<double>{0.0, 10.0}, value));
  EXPECT_EQ(error_of([&] {
              reader.number("low", Range<double>{0.0, 10.0, true}, value);
            }).message,
            "must be a number in (0, 10]");
  EXPECT_EQ(error_of([&] {
              reader.number("nan", Range<double>{0.0, 10.0}, value);
            }).message,
            "must be a number in [0, 10]");
  EXPECT_EQ(error_of([&] { reader.number("nan", kAnyFiniteNumber, value); }).message,
            "must be a finite number");
  int count = 0;
  EXPECT_EQ(error_of([&] {
              reader.integer("big", Range<int>{0, 10}, count);
            }).message,
            "must be an integer in 0..10");
}

TEST_F(TomlReaderTest, TypesAreNotConverted) {
  const TomlReader reader =
      box("[box]\none = 1\nhalf = 1.5\nwhole = 2.0\nword = \"x\"\nempty = \"\"\n");
  bool flag = false;
  int count = 0;
  double number = 0.0;
  std::string text;
  EXPECT_EQ(error_of([&] { reader.boolean("one", flag); }).message, "must be true or false");
  EXPECT_EQ(error_of([&] {
              reader.integer("half", Range<int>{0, 9}, count);
            }).message,
            "must be an integer in 0..9");
  EXPECT_EQ(error_of([&] { reader.integer("whole", Range<int>{0, 9}, count); }).field, "box.whole");
  EXPECT_EQ(error_of([&] {
              reader.number("word", Range<double>{0.0, 1.0}, number);
            }).message,
            "must be a number in [0, 1]");
  EXPECT_EQ(error_of([&] { reader.text("one", text); }).message, "must be a string");
  EXPECT_NO_THROW(reader.text("empty", text));
  EXPECT_EQ(error_of([&] { reader.non_empty_text("empty", text); }).message,
            "must be a non-empty string");
}

TEST_F(TomlReaderTest, SceneWordingSaysExpected) {
  const TomlReader reader = box("[box]\none = 1\nbig = 11\nword = \"x\"\n", kSceneWording);
  bool flag = false;
  int count = 0;
  float number = 0.0f;
  EXPECT_EQ(error_of([&] { reader.boolean("one", flag); }).message, "expected true or false");
  EXPECT_EQ(error_of([&] {
              reader.integer("big", Range<int>{0, 10}, count);
            }).message,
            "expected an integer in [0, 10]");
  EXPECT_EQ(error_of([&] {
              reader.number("word", Range<float>{0.25f, 4.0f}, number);
            }).message,
            "expected a number in [0.25, 4]");
  EXPECT_EQ(error_of([&] {
              reader.number("big", Range<float>{0.25f, 4.0f}, number);
            }).message,
            "must be a number in [0.25, 4]");
}

TEST_F(TomlReaderTest, SettingsWordingSaysExpectedForRangesToo) {
  const TomlReader reader = box("[box]\nbig = 11\n", kSettingsWording);
  double number = 0.0;
  EXPECT_EQ(error_of([&] {
              reader.number("big", Range<double>{1.0, 10.0}, number);
            }).message,
            "expected a number in [1, 10]");
}

TEST_F(TomlReaderTest, UnknownFieldsAreRejectedAtTheirLine) {
  const TomlReader reader = box("[box]\nwidth_m = 1\nwidht_m = 2\n");
  double width_m = 0.0;
  reader.number("width_m", Range<double>{0.0, 10.0}, width_m);
  reader.node("depth_m");  // asked for, absent: known all the same
  const SourceError error = error_of([&] { reader.reject_unknown(); });
  EXPECT_EQ(error.describe(), "f.toml:3: box.widht_m: unknown field (expected width_m, depth_m)");

  const TomlReader scene = box("[box]\nwidht_m = 2\n", kSceneWording);
  EXPECT_EQ(error_of([&] { scene.reject_unknown(); }).describe(),
            "f.toml:2: box.widht_m: unknown field");
}

TEST_F(TomlReaderTest, SectionsAreReadersOfTheirOwn) {
  const TomlReader reader = box("[box]\npose = { yaw = 400 }\nsize = 3\n");
  const std::optional<TomlReader> pose = reader.section("pose");
  ASSERT_TRUE(pose);
  EXPECT_FALSE(reader.section("tracker"));
  double yaw = 0.0;
  EXPECT_EQ(error_of([&] {
              pose->number("yaw", Range<double>{-360.0, 360.0}, yaw);
            }).describe(),
            "f.toml:2: box.pose.yaw: must be a number in [-360, 360]");
  EXPECT_EQ(error_of([&] { reader.section("size"); }).describe(),
            "f.toml:3: box.size: expected a table");
  EXPECT_EQ(error_of([&] { reader.fail(nullptr, "", "incomplete"); }).describe(),
            "f.toml:1: box: incomplete");
}

TEST_F(TomlReaderTest, Vec3AndColour) {
  const TomlReader reader =
      box("[box]\nat_m = [1, 2.5, -3]\nshort = [1, 2]\nfar = [0, 0, 1e9]\n"
          "ink = [0, 0.5, 1]\nbright = [2, 0, 0]\nnegative = [-0.5, 0, 0]\n",
          kSceneWording);
  glm::vec3 value(0.0f);
  EXPECT_TRUE(reader.vec3("at_m", 1e6f, value));
  EXPECT_EQ(value, glm::vec3(1.0f, 2.5f, -3.0f));
  EXPECT_EQ(error_of([&] { reader.vec3("short", 1e6f, value); }).message, "expected [x, y, z]");
  EXPECT_EQ(error_of([&] { reader.vec3("far", 1e6f, value); }).message,
            "components must be finite numbers within ±1e+06");
  EXPECT_TRUE(reader.colour("ink", value));
  EXPECT_EQ(error_of([&] { reader.colour("bright", value); }).message,
            "components must be finite numbers within ±1");
  EXPECT_EQ(error_of([&] { reader.colour("negative", value); }).message,
            "components must be in [0, 1]");
}

TEST(TomlParse, SyntaxErrorsAndUnreadableFilesAreSourceErrors) {
  const SourceError syntax = error_of([] { parse_toml("a = 1\n[b\n", "f.toml"); });
  EXPECT_EQ(syntax.file, "f.toml");
  EXPECT_EQ(syntax.line, 2);
  EXPECT_EQ(syntax.field, "");
  EXPECT_EQ(error_of([] { parse_settings_file("/nonexistent/f.toml"); }).describe(),
            "/nonexistent/f.toml: No such file or directory");
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("hatchlight-toml-reader-" + std::to_string(getpid()) + ".toml"))
                               .string();
  std::ofstream(path) << "a = 1\n";
  EXPECT_EQ(parse_settings_file(path)["a"].value<int>(), 1);
  std::filesystem::remove(path);
}

TEST(TomlResults, ErrorsBecomeResultsOrTheLoadersOwnExceptions) {
  const auto failing = [] { return parse_toml("[b\n", "f.toml"); };
  const control::Result<toml::table, SourceError> result = as_result(failing);
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().line, 1);
  EXPECT_TRUE(as_result([] { return 3; }));
  try {
    rethrow_as<std::runtime_error>(failing);
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()).rfind("f.toml:1: ", 0), 0u) << error.what();
  }
}

}  // namespace
}  // namespace hatchlight::util
