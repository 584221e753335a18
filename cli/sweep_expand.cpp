// Expanding a sweep: each run's values applied by key path to the base mission's YAML tree,
// then the whole mission validated by the project's loader before anything runs.
#include <cstdio>
#include <filesystem>
#include <random>
#include <set>
#include <variant>

#include "mission/load_mission.h"
#include "sweep_file.h"
#include "sweep_yaml.h"

namespace swima::cli {

using sweep_yaml::Describe;
using sweep_yaml::Fail;

namespace {

// repetition r of a point runs with seed + r * this (docs/sweeps.md)
constexpr std::uint64_t kRepetitionSeedStride = 1000000;

using Segment = std::variant<std::string, std::size_t>;  // a key, or a list index

std::vector<Segment> ParsePath(const std::string& file, const KeyValue& kv) {
  std::vector<Segment> out;
  const std::string& p = kv.key_path;
  auto bad = [&](const std::string& why) {
    Fail(file, kv.key_mark, kv.key_path,
         "not a key path (" + why +
             "; e.g. agents.firmware.u_max, "
             "pond.obstacles[0].name)");
  };
  std::size_t i = 0;
  while (i < p.size()) {
    std::size_t j = p.find_first_of(".[", i);
    if (j == std::string::npos) j = p.size();
    if (j == i) bad("an empty key");
    out.emplace_back(p.substr(i, j - i));
    i = j;
    while (i < p.size() && p[i] == '[') {
      const std::size_t close = p.find(']', i);
      const std::string digits = p.substr(i + 1, close == std::string::npos ? 0 : close - i - 1);
      if (close == std::string::npos || digits.empty() || digits.size() > 9 ||
          digits.find_first_not_of("0123456789") != std::string::npos)
        bad("a list index is [N]");
      out.emplace_back(static_cast<std::size_t>(std::stoul(digits)));
      i = close + 1;
    }
    if (i < p.size()) {
      if (p[i] != '.') bad("'.' or '[' expected after ']'");
      ++i;
      if (i == p.size()) bad("it ends in '.'");
    }
  }
  if (out.empty()) bad("it is empty");
  return out;
}

// Sets the value at the key path, creating missing mapping keys (the loader then refuses the
// ones that are no mission key). A list index must name an existing item.
void Apply(YAML::Node root, const std::string& file, const KeyValue& kv) {
  const std::vector<Segment> path = ParsePath(file, kv);
  YAML::Node cur;
  cur.reset(root);
  std::string prefix;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const bool last = k + 1 == path.size();
    YAML::Node next;
    if (const auto* key = std::get_if<std::string>(&path[k])) {
      if (!cur.IsMap() && !cur.IsNull())
        Fail(file, kv.key_mark, kv.key_path,
             (prefix.empty() ? "the mission" : prefix) + " is " + Describe(cur) +
                 " in the base mission, not a mapping: it has no key '" + *key + "'");
      if (last) {
        cur[*key] = YAML::Clone(kv.value);
        return;
      }
      if (!cur[*key] || cur[*key].IsNull()) cur[*key] = YAML::Node(YAML::NodeType::Map);
      next.reset(cur[*key]);
      prefix += (prefix.empty() ? "" : ".") + *key;
    } else {
      const std::size_t idx = std::get<std::size_t>(path[k]);
      const std::size_t n = cur.IsSequence() ? cur.size() : 0;
      if (idx >= n)
        Fail(file, kv.key_mark, kv.key_path,
             "key path into a list out of range: " + prefix + " has " + std::to_string(n) +
                 (n == 1 ? " item" : " items") + " in the base mission, [" + std::to_string(idx) +
                 "] is out of range");
      if (last) {
        cur[idx] = YAML::Clone(kv.value);
        return;
      }
      next.reset(cur[idx]);
      prefix += "[" + std::to_string(idx) + "]";
    }
    cur.reset(next);
  }
}

// the run's label in messages: "run 0004 (seed=3, agents.count=8)"
std::string Label(const SweepRun& run) {
  std::string out = "run " + run.id;
  std::string values;
  for (const auto& v : run.axis_values)
    values += (values.empty() ? "" : ", ") + v.key_path + "=" + FlowText(v.value);
  if (run.repetition > 0) values += ", repetition " + std::to_string(run.repetition);
  return values.empty() ? out : out + " (" + values + ")";
}

bool Within(const std::string& inner, const std::string& outer) {
  return inner == outer || (inner.rfind(outer, 0) == 0 && inner.size() > outer.size() &&
                            (inner[outer.size()] == '.' || inner[outer.size()] == '['));
}

// A loader error blames the sweep-file value whose key path holds (or is held by) its key.
[[noreturn]] void Blame(const Sweep& s, const SweepRun& run, const std::filesystem::path& base,
                        const std::vector<KeyValue>& values, const mission::MissionError& e) {
  const KeyValue* best = nullptr;
  for (const auto& kv : values) {
    if ((Within(e.key_path(), kv.key_path) || Within(kv.key_path, e.key_path())) &&
        (!best || kv.key_path.size() > best->key_path.size()))
      best = &kv;
  }
  const std::string where = "in " + Label(run) + " of base mission " + base.string();
  // an unknown key is the key's fault, a bad value the value's
  const bool key_at_fault = e.problem().rfind("unknown key", 0) == 0;
  if (best)
    Fail(s.file, key_at_fault ? best->key_mark : best->mark,
         e.key_path().empty() ? best->key_path : e.key_path(), e.problem() + " (" + where + ")");
  Fail(s.file, mission::SourceMark{}, "", where + ": " + e.what());
}

std::string Emit(const YAML::Node& root) {
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

// The base missions, each valid as it stands (its own errors name its own lines), as YAML.
struct Base {
  std::filesystem::path file;
  YAML::Node yaml;
};

// the run's base: the one its mission axis names (the only one without that axis)
const Base& BaseOf(const std::vector<Base>& bases, const SweepRun& run) {
  for (const auto& v : run.axis_values)
    if (v.key_path == kMissionAxis)
      for (const auto& b : bases)
        if (b.file.stem().string() == v.value.Scalar()) return b;
  return bases.front();
}

void Build(const Sweep& s, const std::vector<Base>& bases, SweepRun& run) {
  const Base& base = BaseOf(bases, run);
  YAML::Node root = YAML::Clone(base.yaml);
  std::vector<KeyValue> values = s.set;
  for (const auto& v : run.axis_values)
    if (v.key_path != kMissionAxis) values.push_back(v);
  for (const auto& kv : values) Apply(root, s.file, kv);
  const std::string name = base.file.string() + " (sweep " + run.id + ")";
  try {
    mission::Mission m = mission::ParseMission(Emit(root), name);
    if (run.repetition > 0) {
      root["seed"] = m.seed + run.repetition * kRepetitionSeedStride;
      m = mission::ParseMission(Emit(root), name);
    }
  } catch (const mission::MissionError& e) {
    Blame(s, run, base.file, values, e);
  }
  run.mission_yaml = Emit(root);
}

// the points of the sweep: one value index per axis (continuous axes: drawn values)
std::vector<std::vector<KeyValue>> Points(const Sweep& s) {
  std::vector<std::vector<KeyValue>> points;
  if (!s.random) {
    std::vector<std::size_t> idx(s.axes.size(), 0);
    for (;;) {
      std::vector<KeyValue> p;
      for (std::size_t a = 0; a < s.axes.size(); ++a) p.push_back(s.axes[a].values[idx[a]]);
      points.push_back(std::move(p));
      std::size_t a = s.axes.size();
      while (a > 0 && ++idx[a - 1] == s.axes[a - 1].values.size()) idx[--a] = 0;
      if (a == 0) return points;
    }
  }
  // random: mt19937_64 and plain arithmetic on its output are the same on every platform
  std::mt19937_64 rng(s.sampling_seed);
  std::set<std::vector<std::string>> seen;
  for (std::size_t tries = 0; points.size() < s.samples && tries < s.samples * 100 + 1000;
       ++tries) {
    std::vector<KeyValue> p;
    std::vector<std::string> key;
    for (const auto& axis : s.axes) {
      if (axis.continuous) {
        const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
        const double v =
            axis.continuous->first + (axis.continuous->second - axis.continuous->first) * u;
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        p.push_back({axis.key_path, YAML::Node(std::string(buf)), axis.mark, axis.mark});
      } else {
        p.push_back(axis.values[rng() % axis.values.size()]);
      }
      key.push_back(FlowText(p.back().value));
    }
    if (seen.insert(key).second) points.push_back(std::move(p));
  }
  if (points.size() < s.samples)
    Fail(s.file, mission::SourceMark{}, "sampling.random.samples",
         "found only " + std::to_string(points.size()) + " distinct points");
  return points;
}

}  // namespace

std::vector<SweepRun> ExpandSweep(const Sweep& s) {
  std::vector<Base> bases;
  for (const auto& f : s.base_missions) {
    // each base mission must be valid as it stands: its own errors name its own lines
    (void)mission::LoadMission(f);
    bases.push_back(
        {f, sweep_yaml::LoadNoAliases(
                sweep_yaml::ReadText(f.string(), mission::kMaxMissionFileBytes, "mission file"),
                f.string())});
  }
  const auto points = Points(s);
  const std::size_t total = points.size() * s.repetitions;
  const int width = std::max<int>(4, static_cast<int>(std::to_string(total - 1).size()));
  std::vector<SweepRun> runs;
  runs.reserve(total);
  for (const auto& p : points) {
    for (std::size_t r = 0; r < s.repetitions; ++r) {
      SweepRun run;
      run.index = runs.size();
      char id[32];
      std::snprintf(id, sizeof id, "%0*zu", width, run.index);
      run.id = id;
      run.axis_values = p;
      run.repetition = r;
      Build(s, bases, run);
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

}  // namespace swima::cli
