// Reading a sweep file: structure and types; the runs' missions are checked in sweep_expand.
#include "sweep_file.h"

#include <fnmatch.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "sweep_yaml.h"

namespace swima::cli {

using sweep_yaml::Describe;
using sweep_yaml::Fail;
using sweep_yaml::MarkOf;

namespace {

// report.json figures collected when the sweep file names none (docs/sweeps.md).
const std::vector<std::string> kDefaultCollect = {"end_reason",
                                                  "sim_time_s",
                                                  "survey.coverage_fraction",
                                                  "survey.map_nrmse",
                                                  "survey.map_rmse",
                                                  "survey.agents_lost",
                                                  "agents.energy_j",
                                                  "agents.brownouts",
                                                  "agents.wall_contacts",
                                                  "agents.obstacle_contacts"};

struct Reader {
  const std::string& file;

  double Number(const YAML::Node& n, const std::string& key) const {
    if (n.IsScalar() && n.Tag() != "!") {
      const std::string& s = n.Scalar();
      double v = 0;
      const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
      if (ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(v)) return v;
    }
    Fail(file, n, key, "expected a number, got " + Describe(n));
  }
  std::uint64_t Count(const YAML::Node& n, const std::string& key, std::uint64_t lo,
                      std::uint64_t hi) const {
    const double v = Number(n, key);
    if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi))
      Fail(file, n, key,
           "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
               ", got " + Describe(n));
    return static_cast<std::uint64_t>(v);
  }
  std::string Text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) Fail(file, n, key, "expected text, got " + Describe(n));
    return n.Scalar();
  }
  // a mapping whose keys are all in `known`
  void RequireMap(const YAML::Node& n, const std::string& key,
                  const std::set<std::string>& known) const {
    if (!n.IsMap()) Fail(file, n, key, "expected a mapping, got " + Describe(n));
    for (const auto& kv : n) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
      if (known.empty() || known.count(k)) continue;
      std::string list;
      for (const auto& s : known) list += (list.empty() ? "" : ", ") + s;
      Fail(file, kv.first, key.empty() ? k : key + "." + k,
           "unknown key '" + k + "' (known: " + list + ")");
    }
  }
};

std::string NumberText(double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, ptr);
}

// {from, to[, step]}: the values, or a continuous interval (no step, not whole numbers)
void ParseRange(const Reader& r, const YAML::Node& n, SweepAxis& axis, const std::string& key) {
  r.RequireMap(n, key, {"from", "to", "step"});
  if (!n["from"] || !n["to"]) Fail(r.file, n, key, "a range needs from and to");
  const double from = r.Number(n["from"], key + ".from");
  const double to = r.Number(n["to"], key + ".to");
  if (to < from) Fail(r.file, n["to"], key + ".to", "to must not be below from");
  const bool whole = from == std::floor(from) && to == std::floor(to);
  if (!n["step"] && !whole) {
    axis.continuous = std::make_pair(from, to);
    return;
  }
  const double step = n["step"] ? r.Number(n["step"], key + ".step") : 1.0;
  if (!(step > 0)) Fail(r.file, n["step"], key + ".step", "step must be greater than 0");
  const double count = std::floor((to - from) / step * (1 + 1e-12)) + 1;
  if (count > static_cast<double>(kMaxSweepRuns))
    Fail(r.file, n, key,
         "the range has " + NumberText(count) + " values; a sweep holds at most " +
             std::to_string(kMaxSweepRuns) + " runs");
  const bool integers = whole && step == std::floor(step);
  for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i) {
    const double v = from + static_cast<double>(i) * step;
    const std::string text = integers ? std::to_string(static_cast<long long>(v)) : NumberText(v);
    axis.values.push_back({axis.key_path, YAML::Node(text), MarkOf(n), axis.mark});
  }
}

void ParseAxes(const Reader& r, const YAML::Node& axes, Sweep& s) {
  if (!axes.IsMap() || axes.size() == 0)
    Fail(r.file, axes, "axes",
         "expected a mapping of mission key paths to values, got " + Describe(axes));
  for (const auto& kv : axes) {
    SweepAxis axis;
    axis.key_path = r.Text(kv.first, "axes");
    axis.mark = MarkOf(kv.first);
    const std::string key = "axes." + axis.key_path;
    if (kv.second.IsSequence()) {
      if (kv.second.size() == 0) Fail(r.file, kv.second, key, "an axis needs at least one value");
      if (kv.second.size() > kMaxSweepRuns)
        Fail(r.file, kv.second, key,
             "too many values (at most " + std::to_string(kMaxSweepRuns) + ")");
      for (const auto& v : kv.second)
        axis.values.push_back({axis.key_path, v, MarkOf(v), axis.mark});
    } else if (kv.second.IsMap()) {
      ParseRange(r, kv.second, axis, key);
    } else {
      Fail(r.file, kv.second, key,
           "expected a list of values or a range {from, to, step}, got " + Describe(kv.second));
    }
    s.axes.push_back(std::move(axis));
  }
}

void ParseSampling(const Reader& r, const YAML::Node& n, Sweep& s) {
  if (n.IsScalar() && n.Scalar() == "grid") return;
  r.RequireMap(n, "sampling", {"random"});
  if (!n["random"]) Fail(r.file, n, "sampling", "expected grid or {random: {samples, seed}}");
  const YAML::Node rnd = n["random"];
  r.RequireMap(rnd, "sampling.random", {"samples", "seed"});
  if (!rnd["samples"]) Fail(r.file, rnd, "sampling.random", "missing required key 'samples'");
  s.random = true;
  s.samples = r.Count(rnd["samples"], "sampling.random.samples", 1, kMaxSweepRuns);
  if (rnd["seed"])
    s.sampling_seed = r.Count(rnd["seed"], "sampling.random.seed", 0, std::uint64_t{1} << 53);
}

void ParsePass(const Reader& r, const YAML::Node& n, Sweep& s) {
  if (n.IsScalar()) {
    if (n.Scalar() != "survey")
      Fail(r.file, n, "pass",
           "expected survey (the survey's rule) or a mapping of figures to {min, max}, got " +
               Describe(n));
    s.survey_pass = true;
    return;
  }
  r.RequireMap(n, "pass", {});
  for (const auto& kv : n) {
    PassRule rule;
    rule.figure = r.Text(kv.first, "pass");
    const std::string key = "pass." + rule.figure;
    r.RequireMap(kv.second, key, {"min", "max"});
    if (kv.second["min"]) rule.min = r.Number(kv.second["min"], key + ".min");
    if (kv.second["max"]) rule.max = r.Number(kv.second["max"], key + ".max");
    s.pass.push_back(rule);
  }
}

// grid product or samples, times repetitions: at most kMaxSweepRuns, checked before expanding
void CheckRunCount(const Reader& r, const YAML::Node& root, const Sweep& s) {
  double points = 1;
  for (const auto& a : s.axes) {
    if (a.continuous && !s.random)
      Fail(r.file, a.mark, "axes." + a.key_path,
           "a range of non-whole numbers needs a step under grid sampling");
    if (!a.continuous) points *= static_cast<double>(a.values.size());
  }
  const double runs =
      (s.random ? static_cast<double>(s.samples) : points) * static_cast<double>(s.repetitions);
  if (runs > static_cast<double>(kMaxSweepRuns)) {
    const YAML::Node at = s.random ? root["sampling"] : root["axes"];
    char count[32];
    std::snprintf(count, sizeof count, "%.0f", runs);
    Fail(r.file, at, s.random ? "sampling.random.samples" : "axes",
         std::string("the sweep expands to ") + count + " runs; a sweep holds at most " +
             std::to_string(kMaxSweepRuns));
  }
  const bool all_discrete =
      std::none_of(s.axes.begin(), s.axes.end(), [](const SweepAxis& a) { return a.continuous; });
  if (s.random && all_discrete && static_cast<double>(s.samples) > points)
    Fail(r.file, root["sampling"], "sampling.random.samples",
         "asks for " + std::to_string(s.samples) + " distinct points of a grid of " +
             NumberText(points));
}

// One base: a file, or a pattern with * or ? in its file name (sorted matches).
std::vector<std::filesystem::path> BaseFiles(const Reader& r, const YAML::Node& n,
                                             const std::filesystem::path& sweep_dir) {
  std::filesystem::path base = r.Text(n, "base");
  if (base.is_relative()) base = sweep_dir / base;
  const std::string pattern = base.filename().string();
  if (pattern.find_first_of("*?[") == std::string::npos) return {base};
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(base.parent_path(), ec))
    if (fnmatch(pattern.c_str(), e.path().filename().c_str(), FNM_PERIOD) == 0)
      out.push_back(e.path());
  if (out.empty()) Fail(r.file, n, "base", "no mission file matches '" + base.string() + "'");
  std::sort(out.begin(), out.end());
  return out;
}

// base: a mission file, a pattern, or a list of them; several make the mission axis
void ParseBase(const Reader& r, const YAML::Node& n, const std::filesystem::path& sweep_dir,
               Sweep& s) {
  if (n.IsSequence()) {
    if (n.size() == 0) Fail(r.file, n, "base", "a list of base missions needs at least one");
    for (const auto& item : n)
      for (auto& f : BaseFiles(r, item, sweep_dir)) s.base_missions.push_back(std::move(f));
  } else {
    s.base_missions = BaseFiles(r, n, sweep_dir);
  }
  if (s.base_missions.size() == 1) return;
  SweepAxis axis;
  axis.key_path = kMissionAxis;
  axis.mark = MarkOf(n);
  std::set<std::string> names;
  for (const auto& f : s.base_missions) {
    const std::string name = f.stem().string();
    if (!names.insert(name).second)
      Fail(r.file, n, "base", "two base missions are both named '" + name + "'");
    axis.values.push_back({kMissionAxis, YAML::Node(name), MarkOf(n), MarkOf(n)});
  }
  s.axes.push_back(std::move(axis));
}

}  // namespace

Sweep LoadSweep(const std::filesystem::path& path) {
  Sweep s;
  s.file = path.string();
  const Reader r{s.file};
  const YAML::Node root = sweep_yaml::LoadNoAliases(
      sweep_yaml::ReadText(s.file, kMaxSweepFileBytes, "sweep file"), s.file);
  r.RequireMap(
      root, "",
      {"name", "description", "base", "set", "axes", "sampling", "repetitions", "collect", "pass"});
  for (const char* k : {"name", "base", "axes"})
    if (!root[k]) Fail(s.file, root, k, "missing required key");
  s.name = r.Text(root["name"], "name");
  if (s.name.empty() ||
      s.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                               "0123456789_.-") != std::string::npos ||
      s.name[0] == '.')
    Fail(s.file, root["name"], "name",
         "must be a word of letters, digits, _ . - (it names the output directory)");
  ParseBase(r, root["base"], path.parent_path(), s);
  if (root["set"]) {
    r.RequireMap(root["set"], "set", {});
    for (const auto& kv : root["set"])
      s.set.push_back({r.Text(kv.first, "set"), kv.second, MarkOf(kv.second), MarkOf(kv.first)});
  }
  ParseAxes(r, root["axes"], s);
  if (root["sampling"]) ParseSampling(r, root["sampling"], s);
  if (root["repetitions"])
    s.repetitions = r.Count(root["repetitions"], "repetitions", 1, kMaxSweepRuns);
  if (root["collect"]) {
    if (!root["collect"].IsSequence())
      Fail(s.file, root["collect"], "collect",
           "expected a list of report.json paths, got " + Describe(root["collect"]));
    for (const auto& c : root["collect"]) s.collect.push_back(r.Text(c, "collect"));
  } else {
    s.collect = kDefaultCollect;
  }
  if (root["pass"]) ParsePass(r, root["pass"], s);
  CheckRunCount(r, root, s);
  return s;
}

std::string FlowText(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << value;
  return out.c_str();
}

}  // namespace swima::cli
