#include "mission/detail/yaml_field.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <utility>

#include "mission/mission_error.h"

namespace swima::mission::detail {

using namespace std::string_literals;
namespace {

std::string Quote(std::string_view text) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  if (text.size() > kMax) {
    out.append(text.substr(0, kMax));
    out += "...";
  } else {
    out.append(text);
  }
  out += "'";
  return out;
}

std::string JoinChoices(const std::vector<std::string_view>& choices) {
  std::string out;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) out += ", ";
    out.append(choices[i]);
  }
  return out;
}

std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1);
  std::vector<std::size_t> cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitute = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, substitute});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

bool IsNonFiniteSpelling(std::string_view s) {
  std::string lower;
  for (char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!lower.empty() && (lower[0] == '+' || lower[0] == '-')) lower.erase(0, 1);
  return lower == ".inf" || lower == ".nan" || lower == "inf" || lower == "nan" ||
         lower == "infinity";
}

enum class NumberParse { kOk, kNotANumber, kNonFinite };

NumberParse ParseDouble(std::string_view s, double& out) {
  if (IsNonFiniteSpelling(s)) return NumberParse::kNonFinite;
  std::string_view body = s;
  if (!body.empty() && body[0] == '+') body.remove_prefix(1);
  if (body.empty() || body[0] == '+') return NumberParse::kNotANumber;
  // from_chars refuses a leading '.', which YAML allows (".5").
  std::string buffer;
  if (body[0] == '.' || (body.size() > 1 && body[0] == '-' && body[1] == '.')) {
    buffer.assign(body);
    buffer.insert(buffer[0] == '-' ? 1 : 0, "0");
    body = buffer;
  }
  const char* first = body.data();
  const char* last = body.data() + body.size();
  const auto [ptr, ec] = std::from_chars(first, last, out, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) return NumberParse::kNonFinite;
  if (ec != std::errc() || ptr != last) return NumberParse::kNotANumber;
  if (!std::isfinite(out)) return NumberParse::kNonFinite;
  return NumberParse::kOk;
}

}  // namespace

std::optional<std::string> NearestName(std::string_view word,
                                       const std::vector<std::string_view>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (std::string_view c : candidates) {
    const std::size_t d = EditDistance(word, c);
    if (!best || d < best_distance) {
      best = std::string(c);
      best_distance = d;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  if (best && best_distance <= limit) return best;
  return std::nullopt;
}

Field::Field(const std::string* file, YAML::Node node, std::string path)
    : file_(file), node_(std::move(node)), path_(std::move(path)) {}

SourceMark Field::mark() const {
  const YAML::Mark m = node_.Mark();
  if (m.is_null() || m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

void Field::Fail(const std::string& problem) const {
  FailAt(path_, problem);
}

void Field::FailAt(const std::string& path, const std::string& problem) const {
  const SourceMark m = mark();
  throw MissionError(*file_, m.line, m.column, path, problem);
}

std::string Field::Describe() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsSequence()) return "a list";
  if (node_.IsMap()) return "a mapping";
  return Quote(node_.Scalar());
}

double Field::Number() const {
  if (!node_.IsScalar() || node_.Tag() == "!") Fail("expected a number, got "s + Describe());
  double value = 0.0;
  switch (ParseDouble(node_.Scalar(), value)) {
    case NumberParse::kOk:
      return value;
    case NumberParse::kNonFinite:
      Fail("expected a finite number, got "s + Describe());
    case NumberParse::kNotANumber:
      break;
  }
  Fail("expected a number, got "s + Describe());
}

double Field::NumberIn(double lo, double hi) const {
  const double v = Number();
  if (v < lo || v > hi) {
    Fail("must be between "s + FormatNumber(lo) + " and " + FormatNumber(hi) + ", got " +
         FormatNumber(v));
  }
  return v;
}

double Field::Positive(double max) const {
  const double v = Number();
  if (!(v > 0.0)) Fail("must be greater than 0, got "s + FormatNumber(v));
  if (v > max) Fail("must be at most "s + FormatNumber(max) + ", got " + FormatNumber(v));
  return v;
}

double Field::NonNegative(double max) const {
  const double v = Number();
  if (v < 0.0) Fail("must not be negative, got "s + FormatNumber(v));
  if (v > max) Fail("must be at most "s + FormatNumber(max) + ", got " + FormatNumber(v));
  return v;
}

double Field::AtLeast(double lo, double max, std::string_view reason) const {
  const double v = Number();
  if (!(v >= lo)) {
    Fail("must be at least "s + FormatNumber(lo) + " (" + std::string(reason) + "), got " +
         FormatNumber(v));
  }
  if (v > max) Fail("must be at most "s + FormatNumber(max) + ", got " + FormatNumber(v));
  return v;
}

std::int64_t Field::Integer(std::int64_t lo, std::int64_t hi) const {
  if (!node_.IsScalar() || node_.Tag() == "!") Fail("expected a whole number, got "s + Describe());
  std::string_view s = node_.Scalar();
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  std::int64_t value = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec == std::errc::result_out_of_range) {
    Fail("out of range: must be between "s + std::to_string(lo) + " and " + std::to_string(hi) +
         ", got " + Describe());
  }
  if (ec != std::errc() || ptr != s.data() + s.size()) {
    Fail("expected a whole number, got "s + Describe());
  }
  if (value < lo || value > hi) {
    if (lo == 1 && value <= 0) Fail("must be at least 1, got "s + std::to_string(value));
    Fail("must be between "s + std::to_string(lo) + " and " + std::to_string(hi) + ", got " +
         std::to_string(value));
  }
  return value;
}

std::uint64_t Field::Unsigned() const {
  if (!node_.IsScalar() || node_.Tag() == "!") Fail("expected a whole number, got "s + Describe());
  std::string_view s = node_.Scalar();
  if (!s.empty() && s[0] == '-') Fail("must not be negative, got "s + Describe());
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  std::uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec == std::errc::result_out_of_range) {
    Fail("out of range: must fit in 64 bits, got "s + Describe());
  }
  if (ec != std::errc() || ptr != s.data() + s.size()) {
    Fail("expected a whole number, got "s + Describe());
  }
  return value;
}

bool Field::Bool() const {
  if (node_.IsScalar() && node_.Tag() != "!") {
    const std::string& s = node_.Scalar();
    for (const char* t : {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"}) {
      if (s == t) return true;
    }
    for (const char* f : {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"}) {
      if (s == f) return false;
    }
  }
  Fail("expected true or false, got "s + Describe());
}

std::string Field::Text() const {
  if (!node_.IsScalar()) Fail("expected text, got "s + Describe());
  return node_.Scalar();
}

std::string Field::Choice(std::initializer_list<std::string_view> choices) const {
  const std::vector<std::string_view> list(choices);
  if (!node_.IsScalar()) Fail("expected one of "s + JoinChoices(list) + ", got " + Describe());
  const std::string& s = node_.Scalar();
  for (std::string_view c : list) {
    if (s == c) return s;
  }
  std::string problem = "unknown value "s + Quote(s);
  if (const auto near = NearestName(s, list)) problem += "; did you mean '"s + *near + "'?";
  problem += " (one of: "s + JoinChoices(list) + ")";
  Fail(problem);
}

geom::Vec2 Field::Point() const {
  if (!node_.IsSequence() || node_.size() != 2) {
    Fail("expected a point [x, y] in metres, got "s + Describe());
  }
  const std::vector<Field> items = Items(2);
  const double x = items[0].NumberIn(-kMaxCoordinateM, kMaxCoordinateM);
  const double y = items[1].NumberIn(-kMaxCoordinateM, kMaxCoordinateM);
  return {x, y};
}

std::vector<Field> Field::Items(std::size_t max_items) const {
  std::vector<Field> out;
  if (!node_.IsDefined() || node_.IsNull()) return out;
  if (!node_.IsSequence()) Fail("expected a list, got "s + Describe());
  if (node_.size() > max_items) {
    Fail("too many entries: "s + std::to_string(node_.size()) + " (at most " +
         std::to_string(max_items) + ")");
  }
  out.reserve(node_.size());
  std::size_t i = 0;
  for (const YAML::Node& item : node_) {
    out.emplace_back(file_, item, path_ + "[" + std::to_string(i) + "]");
    ++i;
  }
  return out;
}

MapFields Field::Map(const std::vector<std::string_view>& names) const {
  std::vector<std::pair<std::string, YAML::Node>> entries;
  if (!node_.IsDefined() || node_.IsNull()) return MapFields(*this, std::move(entries));
  if (!node_.IsMap()) Fail("expected a mapping (key: value lines), got "s + Describe());
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const YAML::Node key = it->first;
    const Field key_field(file_, key, path_);
    if (!key.IsScalar()) key_field.Fail("keys must be plain names, got "s + key_field.Describe());
    const std::string name = key.Scalar();
    const std::string child_path = path_.empty() ? name : path_ + "." + name;
    const bool is_known = std::find(names.begin(), names.end(), name) != names.end();
    if (!is_known) {
      std::string problem = "unknown key "s + Quote(name);
      if (const auto near = NearestName(name, names)) {
        problem += "; did you mean '"s + *near + "'?";
      }
      problem += " (known keys here: "s + JoinChoices(names) + ")";
      key_field.FailAt(child_path, problem);
    }
    if (!seen.insert(name).second) key_field.FailAt(child_path, "duplicate key "s + Quote(name));
    entries.emplace_back(name, it->second);
  }
  return MapFields(*this, std::move(entries));
}

MapFields Field::Map(std::initializer_list<std::string_view> known) const {
  return Map(std::vector<std::string_view>(known));
}

MapFields::MapFields(Field self, std::vector<std::pair<std::string, YAML::Node>> entries)
    : self_(std::move(self)), entries_(std::move(entries)) {}

bool MapFields::Has(std::string_view key) const {
  return Get(key).has_value();
}

std::optional<Field> MapFields::Get(std::string_view key) const {
  for (const auto& [name, node] : entries_) {
    if (name == key) {
      const std::string path = self_.path().empty() ? name : self_.path() + "." + name;
      return Field(&self_.file(), node, path);
    }
  }
  return std::nullopt;
}

Field MapFields::Require(std::string_view key) const {
  if (auto field = Get(key)) return *field;
  const std::string path =
      self_.path().empty() ? std::string(key) : self_.path() + "." + std::string(key);
  self_.FailAt(path, "missing required key '"s + std::string(key) + "'");
}

}  // namespace swima::mission::detail
