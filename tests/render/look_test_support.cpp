#include "look_test_support.h"

#include "npr/ink_tone.h"
#include "scene/scene_controls.h"

namespace hatchlight::testing {

InkedFrame read_frame(app::Exhibit& exhibit) {
  frame::Renderer& renderer = *exhibit.renderer;
  renderer.render(exhibit.controls);
  InkedFrame frame{
      renderer.read_output_rgba(), {}, renderer.read_visibility(), renderer.read_object_ids()};
  frame.tone =
      npr::tone_of_rgba(frame.rgba, renderer.style().ink_srgb, renderer.style().paper_srgb);
  return frame;
}

void apply(app::Exhibit& exhibit, const std::vector<std::string>& tokens) {
  control::ChangeSet changes = scene::apply_tokens(exhibit.controls, tokens, "test");
  exhibit.renderer->invalidate(frame::passes_invalidated_by(changes));
}

bool gl_clean() {
  bool clean = true;
  while (glGetError() != GL_NO_ERROR) clean = false;
  return clean;
}

std::string without_table(const std::string& text, const std::string& name) {
  const std::size_t start = text.find("\n[" + name + "]\n");
  if (start == std::string::npos) return text;
  const std::size_t end = text.find("\n[", start + 1);
  return text.substr(0, start + 1) + (end == std::string::npos ? "" : text.substr(end + 1));
}

}  // namespace hatchlight::testing
