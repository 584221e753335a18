#include "mission/mission_error.h"

#include <utility>

namespace swima::mission {
namespace {

std::string Compose(const std::string& file, int line, int column, const std::string& key_path,
                    const std::string& problem) {
  std::string out = file.empty() ? std::string("<mission>") : file;
  if (line > 0) {
    out += ':';
    out += std::to_string(line);
    if (column > 0) {
      out += ':';
      out += std::to_string(column);
    }
  }
  out += ": ";
  if (!key_path.empty()) {
    out += key_path;
    out += ": ";
  }
  out += problem;
  return out;
}

}  // namespace

MissionError::MissionError(std::string file, int line, int column, std::string key_path,
                           std::string problem)
    : std::runtime_error(Compose(file, line, column, key_path, problem)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_path_(std::move(key_path)),
      problem_(std::move(problem)) {}

}  // namespace swima::mission
