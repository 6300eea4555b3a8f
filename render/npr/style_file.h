#pragma once
// Styles as data: config/styles.toml holds one table per style, 1 to kMaxStyles of them, each
// named as the `style` control then takes it (control::is_choice_name). The control's values
// are the file's tables (ControlState::limit_choices with style_names). Unknown, mistyped or
// out-of-range fields are StyleError "FILE:LINE: STYLE.FIELD: message".
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "npr/style.h"

namespace hatchlight::npr {

// Each style holds a tonal art map (a few hundred KiB of texture) for its whole life.
inline constexpr std::size_t kMaxStyles = 16;

class StyleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::vector<Style> load_style_file(const std::string& path);

// config/styles.toml found as scenes are (scene::find_config_file); throws StyleError when
// none is.
std::vector<Style> load_shipped_styles();

// The styles' names, in the file's order: what the `style` control may take (the first is its
// value when the vocabulary's default, ink, is not among them).
std::vector<std::string> style_names(const std::vector<Style>& styles);

// The style named `name`; throws std::out_of_range when there is none.
const Style& find_style(const std::vector<Style>& styles, const std::string& name);

}  // namespace hatchlight::npr
