#include "dds/type_description.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <set>
#include <stdexcept>

namespace swima::dds {
namespace {

// FieldType.msg: the value types, then +48 for T[N], +96 for T[<=N], +144 for T[].
// .msg char is IDL uint8 and byte is IDL octet (rosidl_adapter's MSG_TYPE_TO_IDL).
constexpr uint8_t kNestedType = 1;
constexpr uint8_t kBoundedString = 21;
constexpr uint8_t kBoundedWString = 22;
constexpr uint8_t kArrayOffset = 48;
constexpr uint8_t kBoundedSequenceOffset = 96;
constexpr uint8_t kUnboundedSequenceOffset = 144;

const std::map<std::string_view, uint8_t>& PrimitiveTypeIds() {
  static const std::map<std::string_view, uint8_t> kIds = {
      {"int8", 2},     {"uint8", 3},  {"char", 3},  {"int16", 4},   {"uint16", 5},
      {"int32", 6},    {"uint32", 7}, {"int64", 8}, {"uint64", 9},  {"float32", 10},
      {"float64", 11}, {"bool", 15},  {"byte", 16}, {"string", 17}, {"wstring", 18}};
  return kIds;
}

// "<type_name>: <what> '<text>'" (built with append: GCC 12's -Wrestrict misfires on operator+)
[[noreturn]] void Fail(std::string_view type_name, std::string_view what, std::string_view text) {
  std::string message(type_name);
  message.append(": ").append(what).append(" '").append(text).append("'");
  throw std::invalid_argument(message);
}

uint64_t PositiveInteger(std::string_view text, std::string_view type_name) {
  uint64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value == 0)
    Fail(type_name, "not a size > 0:", text);
  return value;
}

// "pkg" of "pkg/msg/Name".
std::string_view PackageOf(std::string_view type_name) {
  return type_name.substr(0, type_name.find('/'));
}

// One .msg type string ("float64", "string<=255", "Gid[]", "pkg/Name[<=4]") as a FieldType.
RosFieldType ParseFieldType(std::string_view text, std::string_view owner) {
  RosFieldType type;
  uint8_t offset = 0;
  if (!text.empty() && text.back() == ']') {
    const std::size_t open = text.rfind('[');
    if (open == std::string_view::npos) Fail(owner, "no '[' in", text);
    std::string_view size = text.substr(open + 1, text.size() - open - 2);
    if (size.empty()) {
      offset = kUnboundedSequenceOffset;
    } else if (size.substr(0, 2) == "<=") {
      offset = kBoundedSequenceOffset;
      type.capacity = PositiveInteger(size.substr(2), owner);
    } else {
      offset = kArrayOffset;
      type.capacity = PositiveInteger(size, owner);
    }
    text = text.substr(0, open);
  }
  const auto& primitives = PrimitiveTypeIds();
  if (const auto it = primitives.find(text); it != primitives.end()) {
    type.type_id = it->second;
  } else if (text.substr(0, 8) == "string<=" || text.substr(0, 9) == "wstring<=") {
    const bool wide = text[0] == 'w';
    type.type_id = wide ? kBoundedWString : kBoundedString;
    type.string_capacity = PositiveInteger(text.substr(wide ? 9 : 8), owner);
  } else {
    // a message: "Name" of this package or "pkg/Name"
    const std::size_t slash = text.find('/');
    const std::string_view pkg =
        slash == std::string_view::npos ? PackageOf(owner) : text.substr(0, slash);
    const std::string_view name = slash == std::string_view::npos ? text : text.substr(slash + 1);
    if (pkg.empty() || name.empty() || name.find('/') != std::string_view::npos || text == "time" ||
        text == "duration")
      Fail(owner, "unsupported field type", text);
    type.type_id = kNestedType;
    type.nested_type_name = std::string(pkg) + "/msg/" + std::string(name);
  }
  type.type_id = static_cast<uint8_t>(type.type_id + offset);
  return type;
}

}  // namespace

RosIndividualType ParseMsgFields(std::string_view type_name, std::string_view msg_text) {
  RosIndividualType out;
  out.type_name = std::string(type_name);
  std::string text(msg_text);
  std::replace(text.begin(), text.end(), '\t', ' ');
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + begin, end - begin);
    begin = end + 1;
    // rosidl_adapter: a comment runs from the first '#'; trailing blanks do not count
    line = line.substr(0, line.find('#'));
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.remove_suffix(1);
    if (line.empty()) continue;
    const std::size_t space = line.find(' ');
    if (space == std::string_view::npos) Fail(type_name, "no field name in", line);
    const std::string_view type = line.substr(0, space);
    std::string_view rest = line.substr(space + 1);
    rest.remove_prefix(std::min(rest.find_first_not_of(' '), rest.size()));
    if (type.empty() || rest.empty()) Fail(type_name, "cannot read", line);
    if (rest.find('=') != std::string_view::npos) continue;  // a constant: not a field
    // the name, then an optional default value (never hashed)
    out.fields.push_back(
        {std::string(rest.substr(0, rest.find(' '))), ParseFieldType(type, type_name)});
  }
  if (out.fields.empty())
    out.fields.push_back({"structure_needs_at_least_one_member", {3, 0, 0, {}}});
  return out;
}

RosTypeDescription DescribeRosType(const std::string& type_name, const MsgTextLookup& lookup) {
  RosTypeDescription out;
  out.type_description = ParseMsgFields(type_name, lookup(type_name));
  std::set<std::string> seen;  // each referenced type once
  std::vector<std::string> queue;
  const auto enqueue = [&](const RosIndividualType& t) {
    for (const RosField& f : t.fields)
      if (!f.type.nested_type_name.empty() && seen.insert(f.type.nested_type_name).second)
        queue.push_back(f.type.nested_type_name);
  };
  enqueue(out.type_description);
  std::map<std::string, RosIndividualType> referenced;  // sorted by name, as rosidl sorts them
  while (!queue.empty()) {
    const std::string next = queue.back();
    queue.pop_back();
    RosIndividualType t = ParseMsgFields(next, lookup(next));
    enqueue(t);
    referenced.emplace(next, std::move(t));
  }
  for (auto& [name, t] : referenced) out.referenced_type_descriptions.push_back(std::move(t));
  return out;
}

}  // namespace swima::dds
