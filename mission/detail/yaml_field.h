// Internal to swima_mission: typed, located reads of a yaml-cpp tree. Every failure throws
// MissionError with the file, the node's line and column and the key path.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geom/polygon.h"
#include "mission/detail/format.h"
#include "mission/mission.h"

namespace swima::mission::detail {

// Coordinates and lengths beyond this are rejected (they break the geometry's arithmetic).
inline constexpr double kMaxCoordinateM = 1e6;

class MapFields;

class Field {
 public:
  Field(const std::string* file, YAML::Node node, std::string path);

  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  const YAML::Node& node() const { return node_; }
  SourceMark mark() const;
  bool IsNull() const { return node_.IsNull(); }

  [[noreturn]] void Fail(const std::string& problem) const;
  // the same location, another key path (e.g. to blame a sibling key).
  [[noreturn]] void FailAt(const std::string& path, const std::string& problem) const;

  // numbers: finite, plain (unquoted) scalars.
  double Number() const;
  double NumberIn(double lo, double hi) const;             // lo <= v <= hi
  double Positive(double max = kMaxCoordinateM) const;     // 0 < v <= max
  double NonNegative(double max = kMaxCoordinateM) const;  // 0 <= v <= max
  // lo <= v <= max; below lo the message gives `reason` (why lo is the least that works).
  double AtLeast(double lo, double max, std::string_view reason) const;
  std::int64_t Integer(std::int64_t lo, std::int64_t hi) const;
  std::uint64_t Unsigned() const;
  bool Bool() const;
  std::string Text() const;  // any scalar
  // one of `choices`; otherwise an error suggesting the nearest one.
  std::string Choice(std::initializer_list<std::string_view> choices) const;
  geom::Vec2 Point() const;  // [x, y], each within +-kMaxCoordinateM

  // a list; null counts as empty. At most max_items elements.
  std::vector<Field> Items(std::size_t max_items) const;
  // a mapping whose keys must all be in `known`; null counts as empty.
  MapFields Map(const std::vector<std::string_view>& known) const;
  MapFields Map(std::initializer_list<std::string_view> known) const;

  // "a list", "a mapping", "nothing", or the scalar in quotes.
  std::string Describe() const;

 private:
  const std::string* file_;
  YAML::Node node_;
  std::string path_;
};

class MapFields {
 public:
  MapFields(Field self, std::vector<std::pair<std::string, YAML::Node>> entries);

  const Field& self() const { return self_; }
  bool Has(std::string_view key) const;
  std::optional<Field> Get(std::string_view key) const;
  Field Require(std::string_view key) const;  // "missing required key" when absent

 private:
  Field self_;
  std::vector<std::pair<std::string, YAML::Node>> entries_;
};

// The nearest of `candidates` to `word` by edit distance, if it is near enough to be a typo.
std::optional<std::string> NearestName(std::string_view word,
                                       const std::vector<std::string_view>& candidates);

}  // namespace swima::mission::detail
