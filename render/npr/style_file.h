#pragma once
// Styles as data: config/styles.toml holds one table per style, named as the `style`
// control's values (render/control/vocabulary.cpp), every one of them and no other.
// Unknown, mistyped or out-of-range fields are StyleError "FILE:LINE: STYLE.FIELD: message".
#include <stdexcept>
#include <string>
#include <vector>

#include "npr/style.h"

namespace hatchlight::npr {

class StyleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::vector<Style> load_style_file(const std::string& path);

// config/styles.toml found as scenes are (scene::find_config_file); throws StyleError when
// none is.
std::vector<Style> load_shipped_styles();

// The style named `name`; throws std::out_of_range when there is none.
const Style& find_style(const std::vector<Style>& styles, const std::string& name);

}  // namespace hatchlight::npr
