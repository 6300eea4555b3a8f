#pragma once
// Shared by the look's render tests: small frames of a scene, their ink as tone, and scene
// files written for one test.
#include <string>
#include <vector>

#include "render_test_support.h"

namespace hatchlight::testing {

// The look tests' frame: small enough for llvmpipe, large enough for strokes and outlines.
constexpr int kWidth = 320;
constexpr int kHeight = 180;

struct InkedFrame {
  std::vector<uint8_t> rgba;
  std::vector<float> tone;        // rendered, 0 ink ... 1 paper (npr::tone_of_rgba)
  std::vector<float> visibility;  // -1 where no surface is
  std::vector<int> object_ids;    // scene index + 1; 0 where no surface is
};

// Renders whatever is stale and reads the frame back.
InkedFrame read_frame(app::Exhibit& exhibit);

// Applies K=V tokens as a control message would (the renderer told what they invalidate).
void apply(app::Exhibit& exhibit, const std::vector<std::string>& tokens);

// True when GL has no error queued (and clears the queue).
bool gl_clean();

// A scene file's text without its table `name` ("projector" drops [projector]), the tables
// after it kept: the same scene without one effect.
std::string without_table(const std::string& text, const std::string& name);

}  // namespace hatchlight::testing
