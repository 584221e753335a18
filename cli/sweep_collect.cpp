#include "sweep_collect.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "survey_pass.h"

namespace swima::cli {
namespace fs = std::filesystem;
namespace {

nlohmann::json ReadJsonOr(const std::string& file, nlohmann::json fallback) {
  std::ifstream in(file);
  if (!in) return fallback;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return fallback;
  }
}

nlohmann::json Walk(const nlohmann::json& node, const std::vector<std::string>& keys,
                    std::size_t k) {
  if (k == keys.size()) return node;
  if (node.is_array()) {
    double sum = 0;
    bool any = false;
    for (const auto& item : node) {
      const nlohmann::json v = Walk(item, keys, k);
      if (v.is_number()) {
        sum += v.get<double>();
        any = true;
      }
    }
    return any ? nlohmann::json(sum) : nlohmann::json();
  }
  if (!node.is_object() || !node.contains(keys[k])) return nullptr;
  return Walk(node[keys[k]], keys, k + 1);
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// why a finished run does not pass: the survey's rule, then each figure's range
std::vector<std::string> Failures(const Sweep& s, const nlohmann::json& report) {
  std::vector<std::string> why;
  if (s.survey_pass) why = SurveyRunFailures(report);
  for (const auto& rule : s.pass) {
    const nlohmann::json v = Figure(report, rule.figure);
    if (!v.is_number()) {
      why.push_back("no " + rule.figure + " in report.json");
      continue;
    }
    const double x = v.get<double>();
    if (rule.min && x < *rule.min)
      why.push_back(rule.figure + " " + Num(x) + " < " + Num(*rule.min));
    if (rule.max && x > *rule.max)
      why.push_back(rule.figure + " " + Num(x) + " > " + Num(*rule.max));
  }
  return why;
}

std::string Join(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

std::string Cell(const nlohmann::json& v) {
  std::string s;
  if (v.is_null()) return "";
  if (v.is_string()) {
    s = v.get<std::string>();
  } else if (v.is_number_float()) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v.get<double>());
    s = buf;
  } else {
    s = v.dump();
  }
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

nlohmann::json Figure(const nlohmann::json& report, const std::string& path) {
  std::vector<std::string> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) keys.push_back(k);
  return Walk(report, keys, 0);
}

nlohmann::json CollectRows(const SweepPaths& p, const Sweep& s, const std::vector<SweepRun>& runs) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& run : runs) {
    const std::string dir = p.RunDir(run);
    const nlohmann::json status = ReadJsonOr(dir + "/status.json", nlohmann::json::object());
    const nlohmann::json report = ReadJsonOr(dir + "/report.json", nlohmann::json::object());
    const bool done = RunFinished(p, run);
    nlohmann::json row;
    row["run"] = run.id;
    row["repetition"] = run.repetition;
    for (const auto& v : run.axis_values) row["axes"][v.key_path] = FlowText(v.value);
    row["state"] = done ? "done" : status.value("state", "not run");
    row["exit_code"] = status.contains("exit_code") ? status["exit_code"] : nlohmann::json();
    std::vector<std::string> why;
    if (!done)
      why.push_back(
          row["state"].get<std::string>() +
          (row["exit_code"].is_number() ? " (exit " + row["exit_code"].dump() + ")" : ""));
    else
      why = Failures(s, report);
    row["pass"] = why.empty();
    row["fail_reason"] = Join(why);
    for (const auto& f : s.collect) row["figures"][f] = Figure(report, f);
    row["run_wall_s"] = status.contains("wall_s") ? status["wall_s"] : nlohmann::json();
    row["report_html"] = fs::exists(dir + "/report.html") ? "runs/" + run.id + "/report.html" : "";
    row["stderr_log"] = "runs/" + run.id + "/stderr.log";
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json WriteCollection(const SweepPaths& p, const Sweep& s,
                               const std::vector<SweepRun>& runs) {
  const nlohmann::json rows = CollectRows(p, s, runs);
  fs::create_directories(p.out);
  std::ofstream csv(p.out + "/sweep.csv");
  csv << "run,repetition";
  for (const auto& a : s.axes) csv << ',' << Cell(a.key_path);
  csv << ",state,exit_code,pass";
  for (const auto& f : s.collect) csv << ',' << Cell(f);
  csv << ",fail_reason,run_wall_s\n";
  for (const auto& r : rows) {
    csv << Cell(r["run"]) << ',' << r["repetition"].dump();
    for (const auto& a : s.axes) csv << ',' << Cell(r["axes"][a.key_path]);
    csv << ',' << Cell(r["state"]) << ',' << Cell(r["exit_code"]) << ','
        << (r["pass"].get<bool>() ? "true" : "false");
    for (const auto& f : s.collect) csv << ',' << Cell(r["figures"][f]);
    csv << ',' << Cell(r["fail_reason"]) << ',' << Cell(r["run_wall_s"]) << '\n';
  }
  std::ofstream rates(p.out + "/pass_rates.csv");
  rates << "axis,value,runs,passed,pass_rate\n";
  for (const auto& r : PassRates(s, rows))
    rates << Cell(r["axis"]) << ',' << Cell(r["value"]) << ',' << r["runs"].dump() << ','
          << r["passed"].dump() << ',' << Cell(r["pass_rate"]) << '\n';
  std::ofstream(p.out + "/sweep.html") << SweepHtml(s, rows);
  return rows;
}

nlohmann::json PassRates(const Sweep& s, const nlohmann::json& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& a : s.axes) {
    std::vector<std::string> order;  // values in the order of the runs
    std::map<std::string, std::pair<std::size_t, std::size_t>> counts;  // runs, passed
    for (const auto& r : rows) {
      const std::string v = r["axes"][a.key_path].get<std::string>();
      if (!counts.count(v)) order.push_back(v);
      auto& c = counts[v];
      ++c.first;
      c.second += r["pass"].get<bool>() ? 1 : 0;
    }
    for (const auto& v : order) {
      const auto& [runs, passed] = counts[v];
      out.push_back({{"axis", a.key_path},
                     {"value", v},
                     {"runs", runs},
                     {"passed", passed},
                     {"pass_rate", static_cast<double>(passed) / static_cast<double>(runs)}});
    }
  }
  return out;
}

void PrintFailures(const Sweep& s, const nlohmann::json& rows) {
  std::size_t passed = 0;
  for (const auto& r : rows) {
    if (r["pass"].get<bool>()) {
      ++passed;
      continue;
    }
    std::string values;
    for (const auto& a : s.axes)
      values += " " + a.key_path + "=" + r["axes"][a.key_path].get<std::string>();
    std::printf("run %s%s: %s\n", r["run"].get<std::string>().c_str(), values.c_str(),
                r["fail_reason"].get<std::string>().c_str());
  }
  if (!s.axes.empty()) {
    const std::string first = s.axes.front().key_path;
    std::printf("%-24s %6s %6s %9s\n", first.c_str(), "runs", "passed", "pass rate");
    for (const auto& r : PassRates(s, rows)) {
      if (r["axis"] != first) continue;
      std::printf("%-24s %6zu %6zu %8.0f %%\n", r["value"].get<std::string>().c_str(),
                  r["runs"].get<std::size_t>(), r["passed"].get<std::size_t>(),
                  100.0 * r["pass_rate"].get<double>());
    }
  }
  std::printf(
      "%-24s %6zu %6zu %8.0f %%\n", "all", rows.size(), passed,
      rows.empty() ? 0.0 : 100.0 * static_cast<double>(passed) / static_cast<double>(rows.size()));
}

}  // namespace swima::cli
