#include "sweep_collect.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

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

bool Passes(const Sweep& s, const nlohmann::json& report) {
  for (const auto& rule : s.pass) {
    const nlohmann::json v = Figure(report, rule.figure);
    if (!v.is_number()) return false;
    const double x = v.get<double>();
    if ((rule.min && x < *rule.min) || (rule.max && x > *rule.max)) return false;
  }
  return true;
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
    row["pass"] = done && Passes(s, report);
    for (const auto& f : s.collect) row["figures"][f] = Figure(report, f);
    row["run_wall_s"] = status.contains("wall_s") ? status["wall_s"] : nlohmann::json();
    row["report_html"] = fs::exists(dir + "/report.html") ? "runs/" + run.id + "/report.html" : "";
    row["stderr_log"] = "runs/" + run.id + "/stderr.log";
    rows.push_back(row);
  }
  return rows;
}

std::size_t WriteCollection(const SweepPaths& p, const Sweep& s,
                            const std::vector<SweepRun>& runs) {
  const nlohmann::json rows = CollectRows(p, s, runs);
  fs::create_directories(p.out);
  std::ofstream csv(p.out + "/sweep.csv");
  csv << "run,repetition";
  for (const auto& a : s.axes) csv << ',' << Cell(a.key_path);
  csv << ",state,exit_code,pass";
  for (const auto& f : s.collect) csv << ',' << Cell(f);
  csv << ",run_wall_s\n";
  std::size_t not_done = 0;
  for (const auto& r : rows) {
    csv << Cell(r["run"]) << ',' << r["repetition"].dump();
    for (const auto& a : s.axes) csv << ',' << Cell(r["axes"][a.key_path]);
    csv << ',' << Cell(r["state"]) << ',' << Cell(r["exit_code"]) << ','
        << (r["pass"].get<bool>() ? "true" : "false");
    for (const auto& f : s.collect) csv << ',' << Cell(r["figures"][f]);
    csv << ',' << Cell(r["run_wall_s"]) << '\n';
    not_done += r["state"] == "done" ? 0 : 1;
  }
  std::ofstream(p.out + "/sweep.html") << SweepHtml(s, rows);
  return not_done;
}

}  // namespace swima::cli
