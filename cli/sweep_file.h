// Sweep files (docs/sweeps.md is the schema): a base mission (or several: a suite), axes of
// mission keys by path, grid or random sampling, repetitions, and which report.json figures
// to collect.
//
//   const Sweep s = LoadSweep("missions/sweeps/pond_survey_seeds.yaml");
//   const std::vector<SweepRun> runs = ExpandSweep(s);   // every run's mission, validated
//
// Every problem is a mission::MissionError naming the sweep file, line, column and key,
// raised before anything runs.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mission/mission.h"

namespace swima::cli {

// The most runs one sweep expands to (grid product or samples, times repetitions).
inline constexpr std::size_t kMaxSweepRuns = 100000;
// Sweep files larger than this are refused.
inline constexpr std::size_t kMaxSweepFileBytes = 1024 * 1024;

// One mission key set to one value: the `set:` entries and each axis value of a run.
struct KeyValue {
  std::string key_path;  // e.g. "agents.firmware.u_max", "pond.obstacles[0].name"
  YAML::Node value;
  mission::SourceMark mark;      // of the value in the sweep file
  mission::SourceMark key_mark;  // of its key (a range's values: the axis key)
};

// The axis a sweep of several base missions adds first: its values are the missions' file
// names; it selects the base of each run rather than setting a key.
inline constexpr const char* kMissionAxis = "mission";

struct SweepAxis {
  std::string key_path;      // kMissionAxis for the axis of base missions
  mission::SourceMark mark;  // of the key in the sweep file
  std::vector<KeyValue> values;
  // a range without step under random sampling: drawn uniformly from [from, to]
  std::optional<std::pair<double, double>> continuous;
};

// A pass criterion: the run passes when every figure lies within [min, max].
struct PassRule {
  std::string figure;  // a report.json path
  std::optional<double> min, max;
};

struct Sweep {
  std::string file;  // as given; messages name it
  std::string name;
  // resolved against the sweep file's directory; more than one (a list, or a pattern such as
  // ../suite/*.yaml) adds the axis kMissionAxis in front of the others
  std::vector<std::filesystem::path> base_missions;
  std::vector<KeyValue> set;  // applied to every run, before the axes
  std::vector<SweepAxis> axes;
  bool random = false;              // sampling: random (else grid)
  std::size_t samples = 0;          // random only
  std::uint64_t sampling_seed = 1;  // random only
  std::size_t repetitions = 1;
  std::vector<std::string> collect;  // report.json paths
  std::vector<PassRule> pass;
  bool survey_pass = false;  // `pass: survey`: the survey's rule (survey_pass.h)
};

struct SweepRun {
  std::size_t index = 0;
  std::string id;                     // zero-padded index: the directory under runs/
  std::vector<KeyValue> axis_values;  // one per axis, in the axes' order
  std::size_t repetition = 0;
  std::string mission_yaml;  // the base mission with `set`, the axis values and the seed
};

Sweep LoadSweep(const std::filesystem::path& file);

// Every run, each mission validated by the project's mission loader.
std::vector<SweepRun> ExpandSweep(const Sweep& sweep);

// The value as one line of YAML (flow style): a table cell and a progress label.
std::string FlowText(const YAML::Node& value);

}  // namespace swima::cli
