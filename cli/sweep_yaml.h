// Internal to the sweep files: located YAML reads that fail as mission::MissionError.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "mission/mission.h"
#include "mission/mission_error.h"

namespace swima::cli::sweep_yaml {

inline mission::SourceMark MarkOf(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.is_null() || m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

[[noreturn]] inline void Fail(const std::string& file, mission::SourceMark mark,
                              const std::string& key, const std::string& problem) {
  throw mission::MissionError(file, mark.line, mark.column, key, problem);
}

[[noreturn]] inline void Fail(const std::string& file, const YAML::Node& at, const std::string& key,
                              const std::string& problem) {
  Fail(file, MarkOf(at), key, problem);
}

// Reads a whole file (at most max_bytes); MissionError when it cannot.
std::string ReadText(const std::string& file, std::size_t max_bytes, const char* what);

// Parses one YAML document, refusing aliases (*name): a sweep file has no use for them and a
// recursive one (&a [*a]) makes a tree without end.
YAML::Node LoadNoAliases(const std::string& text, const std::string& file);

// "a list", "a mapping", "nothing", or the scalar in quotes.
std::string Describe(const YAML::Node& n);

}  // namespace swima::cli::sweep_yaml
