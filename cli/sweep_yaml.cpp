#include "sweep_yaml.h"

#include <yaml-cpp/anchor.h>
#include <yaml-cpp/emitterstyle.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace swima::cli::sweep_yaml {
namespace {

// Finds the first alias and counts the documents of a stream.
class AliasFinder : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    if (alias.is_null()) alias = mark;
  }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

  YAML::Mark alias = YAML::Mark::null_mark();
};

}  // namespace

std::string ReadText(const std::string& file, std::size_t max_bytes, const char* what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    Fail(file, mission::SourceMark{}, "", std::string("cannot open ") + what + ": no such file");
  std::ifstream in(file, std::ios::binary);
  if (!in)
    Fail(file, mission::SourceMark{}, "",
         std::string("cannot open ") + what + ": " + std::strerror(errno));
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      Fail(file, mission::SourceMark{}, "",
           std::string("the ") + what + " is larger than " + std::to_string(max_bytes) + " bytes");
  }
  return text;
}

YAML::Node LoadNoAliases(const std::string& text, const std::string& file) {
  try {
    // the first document only: a second one is refused below by YAML::Load's own check
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    AliasFinder finder;
    parser.HandleNextDocument(finder);
    if (!finder.alias.is_null())
      Fail(file, {finder.alias.line + 1, finder.alias.column + 1}, "",
           "YAML aliases (*name) are not allowed in a sweep file: write the value out");
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const bool located = !e.mark.is_null() && e.mark.line >= 0;
    Fail(file,
         located ? mission::SourceMark{e.mark.line + 1, e.mark.column + 1} : mission::SourceMark{},
         "", "YAML syntax error: " + e.msg);
  }
}

std::string Describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "'" + n.Scalar() + "'";
}

}  // namespace swima::cli::sweep_yaml
