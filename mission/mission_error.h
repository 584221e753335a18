// The one error a bad mission file produces.
//
// what() reads like a compiler diagnostic:
//   missions/pond_survey.yaml:12:5: agents.count: must be at least 1, got 0
// with the line and column dropped when unknown and the key path dropped for file-level
// problems (missing file, YAML syntax error, empty file).
#pragma once

#include <stdexcept>
#include <string>

namespace swima::mission {

class MissionError : public std::runtime_error {
 public:
  // line and column are 1-based; 0 means unknown.
  MissionError(std::string file, int line, int column, std::string key_path, std::string problem);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key_path() const { return key_path_; }  // e.g. "agents.count"
  const std::string& problem() const { return problem_; }    // the message without location

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_path_;
  std::string problem_;
};

}  // namespace swima::mission
