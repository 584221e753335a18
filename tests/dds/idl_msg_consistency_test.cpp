// idl/*.idl (what DDS sends) and idl/swarm_msgs/msg/*.msg (what ROS 2 reads) must agree field
// for field. A small parser for the subset of IDL and .msg this project uses.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kIdlDir = fs::path(SWIMA_SOURCE_DIR) / "idl";
const fs::path kMsgDir = kIdlDir / "swarm_msgs" / "msg";

struct Field {
  std::string type;  // in ROS spelling after mapping
  std::string name;
  bool key = false;
  friend bool operator==(const Field&, const Field&) = default;
};

struct Constant {
  std::string type;
  std::string name;
  std::string value;
  friend bool operator==(const Constant&, const Constant&) = default;
};

struct Message {
  std::vector<Field> fields;
  std::vector<Constant> constants;
  std::set<std::string> annotations;  // of the struct (IDL only)
  std::string source;
};

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// IDL type -> .msg type. Unknown types map to "?<type>" and fail the comparison.
std::string RosType(const std::string& idl) {
  static const std::map<std::string, std::string> kMap = {{"boolean", "bool"},
                                                          {"octet", "uint8"},
                                                          {"char", "char"},
                                                          {"int8", "int8"},
                                                          {"uint8", "uint8"},
                                                          {"int16", "int16"},
                                                          {"uint16", "uint16"},
                                                          {"int32", "int32"},
                                                          {"uint32", "uint32"},
                                                          {"int64", "int64"},
                                                          {"uint64", "uint64"},
                                                          {"short", "int16"},
                                                          {"long", "int32"},
                                                          {"float", "float32"},
                                                          {"double", "float64"},
                                                          {"string", "string"},
                                                          {"unsigned short", "uint16"},
                                                          {"unsigned long", "uint32"},
                                                          {"long long", "int64"},
                                                          {"unsigned long long", "uint64"}};
  const auto it = kMap.find(idl);
  return it != kMap.end() ? it->second : "?" + idl;
}

// .msg spelling normalised: byte is the same wire type as uint8 (IDL octet).
std::string NormaliseMsgType(std::string type) {
  if (type.rfind("byte", 0) == 0) type = "uint8" + type.substr(4);
  return type;
}

std::vector<std::string> TokenizeIdl(std::string text) {
  text = std::regex_replace(text, std::regex(R"(/\*[\s\S]*?\*/)"), " ");
  text = std::regex_replace(text, std::regex(R"(//[^\n]*)"), " ");
  std::vector<std::string> tokens;
  const std::regex token(R"([A-Za-z_][A-Za-z0-9_]*|::|"[^"]*"|-?[0-9][0-9A-Za-z_.]*|\S)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), token);
       it != std::sregex_iterator(); ++it) {
    tokens.push_back(it->str());
  }
  return tokens;
}

// Structs in module swarm_msgs::msg::dds_ by ROS name (trailing '_' dropped), with the
// constants of the sibling module <Name>_Constants.
class IdlParser {
 public:
  void Parse(const fs::path& file) {
    tokens_ = TokenizeIdl(ReadFile(file));
    pos_ = 0;
    file_ = file.filename().string();
    modules_.clear();
    while (pos_ < tokens_.size()) Statement();
  }
  std::map<std::string, Message> messages;
  std::vector<std::string> errors;

 private:
  const std::string& Peek(std::size_t ahead = 0) const {
    static const std::string kEnd;
    return pos_ + ahead < tokens_.size() ? tokens_[pos_ + ahead] : kEnd;
  }
  std::string Next() { return pos_ < tokens_.size() ? tokens_[pos_++] : std::string(); }
  void Expect(const std::string& what) {
    const std::string got = Next();
    if (got != what) errors.push_back(file_ + ": expected '" + what + "', got '" + got + "'");
  }
  std::string Scope() const {
    std::string scope;
    for (const auto& m : modules_) scope += (scope.empty() ? "" : "::") + m;
    return scope;
  }
  std::set<std::string> Annotations() {
    std::set<std::string> found;
    while (Peek() == "@") {
      Next();
      found.insert(Next());
      if (Peek() == "(") {
        while (pos_ < tokens_.size() && Next() != ")") {
        }
      }
    }
    return found;
  }
  std::string Type() {
    std::string type = Next();
    if (type == "unsigned" || (type == "long" && Peek() == "long")) {
      type.append(" ").append(Next());
      if (Peek() == "long") type.append(" ").append(Next());
    }
    if (type == "sequence") {
      Expect("<");
      const std::string inner = Type();
      if (Peek() == ",") {  // bounded: sequence<T, N> is not used here
        errors.push_back(file_ + ": bounded sequences are not in the .msg mapping");
        while (Peek() != ">") Next();
      }
      Expect(">");
      return RosType(inner) + "[]";
    }
    if (type == "string" && Peek() == "<") {
      errors.push_back(file_ + ": bounded strings are not in the .msg mapping");
      while (Next() != ">") {
      }
    }
    return RosType(type);
  }
  void Statement() {
    const auto annotations = Annotations();
    const std::string word = Next();
    if (word == "module") {
      modules_.push_back(Next());
      Expect("{");
    } else if (word == "}") {
      if (!modules_.empty()) modules_.pop_back();
      if (Peek() == ";") Next();
    } else if (word == "const") {
      Constant c;
      c.type = Type();
      c.name = Next();
      Expect("=");
      c.value = Next();
      Expect(";");
      const std::string scope = Scope();
      const std::string suffix = "_Constants";
      if (scope.rfind("swarm_msgs::msg::", 0) == 0 && scope.size() > suffix.size() &&
          scope.compare(scope.size() - suffix.size(), suffix.size(), suffix) == 0) {
        const std::string owner = scope.substr(17, scope.size() - 17 - suffix.size());
        messages[owner].constants.push_back(c);
      } else {
        errors.push_back(file_ + ": constant " + c.name +
                         " outside swarm_msgs::msg::<Name>_Constants");
      }
    } else if (word == "struct") {
      std::string name = Next();
      if (Scope() != "swarm_msgs::msg::dds_") {
        errors.push_back(file_ + ": struct " + name + " outside swarm_msgs::msg::dds_");
      }
      if (name.empty() || name.back() != '_') {
        errors.push_back(file_ + ": struct " + name + " lacks the trailing '_' of ROS 2 DDS names");
      } else {
        name.pop_back();
      }
      Message& message = messages[name];
      message.annotations = annotations;
      message.source = file_;
      Expect("{");
      while (pos_ < tokens_.size() && Peek() != "}") {
        const auto member_annotations = Annotations();
        Field field;
        field.type = Type();
        field.name = Next();
        field.key = member_annotations.count("key") > 0;
        for (const auto& a : member_annotations) {
          if (a != "key") errors.push_back(file_ + ": " + name + "." + field.name + " has @" + a);
        }
        Expect(";");
        message.fields.push_back(field);
      }
      Expect("}");
      Expect(";");
    } else if (!word.empty()) {
      errors.push_back(file_ + ": unexpected '" + word + "'");
    }
  }

  std::vector<std::string> tokens_;
  std::size_t pos_ = 0;
  std::string file_;
  std::vector<std::string> modules_;
};

Message ParseMsg(const fs::path& file) {
  Message message;
  message.source = file.filename().string();
  std::istringstream lines(ReadFile(file));
  std::string line;
  const std::regex constant(R"(^\s*(\S+)\s+([A-Z][A-Z0-9_]*)\s*=\s*(\S+)\s*$)");
  const std::regex field(R"(^\s*(\S+)\s+([a-z][a-z0-9_]*)\s*$)");
  while (std::getline(lines, line)) {
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::smatch m;
    if (std::regex_match(line, m, constant)) {
      message.constants.push_back({NormaliseMsgType(m[1]), m[2], m[3]});
    } else if (std::regex_match(line, m, field)) {
      message.fields.push_back({NormaliseMsgType(m[1]), m[2], false});
    } else {
      ADD_FAILURE() << file << ": cannot parse '" << line << "'";
    }
  }
  return message;
}

std::string Describe(const std::vector<Field>& fields) {
  std::string text;
  for (const auto& f : fields) text += "  " + f.type + " " + f.name + "\n";
  return text;
}

class IdlMsgConsistency : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const auto& entry : fs::directory_iterator(kIdlDir)) {
      // the swarm's own IDL; rmw_dds_common.idl is ROS 2's (tests/dds/type_hash_test.cpp)
      if (entry.path().extension() == ".idl" &&
          entry.path().stem().string().rfind("swarm_", 0) == 0)
        idl_.Parse(entry.path());
    }
    for (const auto& entry : fs::directory_iterator(kMsgDir)) {
      if (entry.path().extension() == ".msg")
        msgs_[entry.path().stem().string()] = ParseMsg(entry.path());
    }
  }
  IdlParser idl_;
  std::map<std::string, Message> msgs_;
};

TEST_F(IdlMsgConsistency, IdlParsesCleanly) {
  for (const auto& e : idl_.errors) ADD_FAILURE() << e;
  EXPECT_EQ(idl_.messages.size(), 9u);
}

TEST_F(IdlMsgConsistency, EveryTypeIsFinal) {
  for (const auto& [name, message] : idl_.messages) {
    EXPECT_EQ(message.annotations, std::set<std::string>{"final"})
        << name << "_ in " << message.source;
  }
}

TEST_F(IdlMsgConsistency, SameMessagesOnBothSides) {
  std::set<std::string> idl_names, msg_names;
  for (const auto& [name, message] : idl_.messages) idl_names.insert(name);
  for (const auto& [name, message] : msgs_) msg_names.insert(name);
  EXPECT_EQ(idl_names, msg_names);
}

TEST_F(IdlMsgConsistency, SameFieldsInTheSameOrder) {
  for (const auto& [name, message] : idl_.messages) {
    const auto it = msgs_.find(name);
    if (it == msgs_.end()) continue;  // reported by SameMessagesOnBothSides
    std::vector<Field> idl_fields = message.fields;
    for (auto& f : idl_fields) f.key = false;  // .msg has no keys
    EXPECT_EQ(idl_fields, it->second.fields) << name << ": IDL (" << message.source << ")\n"
                                             << Describe(idl_fields) << ".msg\n"
                                             << Describe(it->second.fields);
    EXPECT_EQ(message.constants, it->second.constants) << name;
  }
}

// agent_id leads every per-agent type as a plain field: no type has a @key, as no ROS 2
// message has one (rmw_cyclonedds' keyless readers never match a keyed writer; TOPICS.md).
TEST_F(IdlMsgConsistency, PerAgentTypesLeadWithAPlainAgentId) {
  for (const std::string name :
       {"AgentTelemetry", "TrackerPose", "HeadingCommand", "PollutionSample"}) {
    const auto& fields = idl_.messages[name].fields;
    ASSERT_FALSE(fields.empty()) << name;
    EXPECT_EQ(fields[0].name, "agent_id") << name;
    EXPECT_EQ(fields[0].type, "uint32") << name;
  }
  for (const auto& [name, message] : idl_.messages)
    for (const auto& f : message.fields) EXPECT_FALSE(f.key) << name << "." << f.name;
}

TEST_F(IdlMsgConsistency, RosPackageListsEveryMsg) {
  const std::string cmake = ReadFile(kIdlDir / "swarm_msgs" / "CMakeLists.txt");
  for (const auto& [name, message] : msgs_) {
    EXPECT_NE(cmake.find("\"msg/" + name + ".msg\""), std::string::npos) << name;
  }
}

}  // namespace
