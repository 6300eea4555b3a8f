#pragma once
// Reads a TOML file; a syntax error becomes ErrorT("PATH:LINE: description"), the format
// every settings and scene error shares.
#include <sstream>
#include <string>

#include <toml++/toml.h>

namespace hatchlight::scene {

template <typename ErrorT>
toml::table parse_toml_file(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& error) {
    std::ostringstream out;
    out << path;
    // toml++ reports a file it cannot open at line 0.
    if (error.source().begin.line > 0) out << ":" << error.source().begin.line;
    out << ": " << error.description();
    throw ErrorT(out.str());
  }
}

}  // namespace hatchlight::scene
