#include "mission/load_mission.h"

#include <yaml-cpp/anchor.h>
#include <yaml-cpp/emitterstyle.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "mission/detail/parse_sections.h"
#include "mission/detail/yaml_field.h"
#include "mission/placement.h"

namespace swima::mission {

using namespace std::string_literals;
namespace {

using detail::Field;
using detail::MapFields;

MissionError FromYaml(const std::string& file, const YAML::Exception& e, const char* what) {
  const bool located = !e.mark.is_null() && e.mark.line >= 0;
  return MissionError(file, located ? e.mark.line + 1 : 0, located ? e.mark.column + 1 : 0, "",
                      std::string(what) + e.msg);
}

// Counts the documents in a stream, stopping at the first empty one. YAML::LoadAll in
// yaml-cpp 0.7 loops forever, allocating, on some malformed input (a stray ',' where a
// document should start: jbeder/yaml-cpp#1040, fixed upstream by #1319 after 0.7.0), so
// the documents are counted here with the same guard as the upstream fix.
class DocumentCounter : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    start = mark;
    depth_ = 0;
    root_is_null = false;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {
    if (depth_ == 0) root_is_null = true;
  }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    ++depth_;
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    ++depth_;
  }
  void OnMapEnd() override { --depth_; }

  YAML::Mark start;
  bool root_is_null = false;

 private:
  int depth_ = 0;
};

struct DocumentCount {
  int count = 0;
  YAML::Mark second_start = YAML::Mark::null_mark();
};

DocumentCount CountDocuments(const std::string& text) {
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  DocumentCounter counter;
  DocumentCount out;
  while (out.count < 2 && parser.HandleNextDocument(counter)) {
    if (counter.root_is_null) break;  // empty: the end, or the start of the 0.7 loop
    ++out.count;
    if (out.count == 2) out.second_start = counter.start;
  }
  return out;
}

// 1-based line of the first character that is not blank or in a comment; 0 if none.
int FirstContentLine(const std::string& text) {
  int line = 1;
  bool in_comment = false;
  for (char c : text) {
    if (c == '\n') {
      ++line;
      in_comment = false;
    } else if (c == '#' && !in_comment) {
      in_comment = true;
    } else if (!in_comment && c != ' ' && c != '\t' && c != '\r') {
      return line;
    }
  }
  return 0;
}

// a present section, or an empty one (all defaults) at the same key path.
Field Section(const MapFields& root, const std::string& file, const char* key) {
  if (auto f = root.Get(key)) return *f;
  return Field(&file, YAML::Node(), key);
}

Mission ParseRoot(const Field& root_field, const std::string& file) {
  Mission mission;
  mission.source_file = file;
  const MapFields root = root_field.Map({"name", "description", "seed", "clock", "pond", "agents",
                                         "pollution", "survey", "end", "outputs", "faults"});
  const Field name = root.Require("name");
  mission.name = name.Text();
  if (mission.name.empty()) name.Fail("the name must not be empty");
  if (auto f = root.Get("description")) mission.description = f->Text();
  if (auto f = root.Get("seed")) mission.seed = f->Unsigned();

  mission.clock = detail::ParseClock(Section(root, file, "clock"));
  mission.pond = detail::ParsePond(root.Require("pond"));
  mission.agents = detail::ParseAgents(root.Require("agents"), mission.pond);
  mission.pollution = detail::ParsePollution(Section(root, file, "pollution"), mission.pond);
  mission.survey = detail::ParseSurvey(Section(root, file, "survey"), mission.pond);
  mission.end = detail::ParseEnd(Section(root, file, "end"));
  mission.outputs = detail::ParseOutputs(Section(root, file, "outputs"));
  mission.faults = detail::ParseFaults(Section(root, file, "faults"), mission.agents.count,
                                       mission.end.max_time_s);
  return mission;
}

}  // namespace

Mission ParseMission(std::string_view yaml_text, const std::string& file_name) {
  const std::string file = file_name;
  if (yaml_text.size() > kMaxMissionFileBytes) {
    throw MissionError(file, 0, 0, "",
                       "the mission text is larger than "s +
                           std::to_string(kMaxMissionFileBytes / (1024 * 1024)) + " MiB");
  }
  const std::string text(yaml_text);
  DocumentCount documents;
  YAML::Node root;
  try {
    documents = CountDocuments(text);
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw FromYaml(file, e, "YAML syntax error: ");
  }
  if (documents.count > 1) {
    const YAML::Mark& m = documents.second_start;
    throw MissionError(file, m.is_null() ? 0 : m.line + 1, m.is_null() ? 0 : m.column + 1, "",
                       "more than one YAML document ('---'): a mission file holds one");
  }
  if (!root.IsDefined() || root.IsNull()) {
    // comments and blank lines only, or content yaml-cpp reads as an empty document.
    if (const int line = FirstContentLine(text); line > 0) {
      throw MissionError(file, line, 1, "",
                         "YAML syntax error: no document could be read here (expected "
                         "`key: value` lines)");
    }
    throw MissionError(file, 0, 0, "", "the mission file is empty (no YAML content)");
  }
  try {
    return ParseRoot(Field(&file, root, ""), file);
  } catch (const YAML::Exception& e) {
    // not expected (every access is checked), but a YAML error must still read as one.
    throw FromYaml(file, e, "cannot read the mission: ");
  }
}

Mission LoadMission(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    throw MissionError(file, 0, 0, "", "cannot open mission file: no such file");
  }
  if (std::filesystem::is_directory(status)) {
    throw MissionError(file, 0, 0, "", "cannot open mission file: it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw MissionError(file, 0, 0, "",
                       std::string("cannot open mission file: ") + std::strerror(errno));
  }
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxMissionFileBytes) {
      throw MissionError(file, 0, 0, "",
                         "the mission file is larger than "s +
                             std::to_string(kMaxMissionFileBytes / (1024 * 1024)) + " MiB");
    }
  }
  if (in.bad()) {
    throw MissionError(file, 0, 0, "",
                       std::string("cannot read mission file: ") + std::strerror(errno));
  }
  return ParseMission(text, file);
}

Mission WithAgentCount(Mission mission, std::size_t agent_count) {
  const std::string file = mission.source_file.string();
  if (agent_count == 0 || agent_count > kMaxAgents) {
    throw MissionError(file, 0, 0, "agents.count",
                       "the agent count must be between 1 and "s + std::to_string(kMaxAgents) +
                           ", got " + std::to_string(agent_count));
  }
  (void)StartPoses(mission, agent_count);  // throws MissionError when they do not fit
  for (std::size_t i = 0; i < mission.faults.size(); ++i) {
    const Fault& fault = mission.faults[i];
    if (const std::string problem = detail::FaultAgentProblem(fault, agent_count);
        !problem.empty()) {
      throw MissionError(file, fault.mark.line, fault.mark.column,
                         "faults["s + std::to_string(i) + "].agent", problem);
    }
  }
  mission.agents.count = agent_count;
  return mission;
}

}  // namespace swima::mission
