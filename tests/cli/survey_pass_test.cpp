// SurveyRunFailures (cli/survey_pass.h): issue #14's pass rule, criterion by criterion.
#include "cli/survey_pass.h"

#include <gtest/gtest.h>

#include <string>

namespace swima::cli {
namespace {

using nlohmann::json;

// a report.json of a clean run: every criterion just inside its limit
json CleanReport() {
  json agent = {{"obstacle_contacts", 0}, {"wall_contacts", 0}, {"brownouts", 0}};
  return {{"end_reason", "survey_complete"},
          {"agents", json::array({agent, agent})},
          {"survey",
           {{"coverage_fraction", 0.95},
            {"map_nrmse", 0.15},
            {"source_errors_m", {0.15, 0.02}},
            {"sources_active_at_end", {true, true}},
            {"agents_lost", 0},
            {"agents_retrieved", 2}}}};
}

// the one reason, or a message listing all of them
std::string Only(const std::vector<std::string>& why) {
  if (why.size() == 1) return why[0];
  std::string all = std::to_string(why.size()) + " reasons:";
  for (const auto& w : why) all += " [" + w + "]";
  return all;
}

TEST(SurveyPass, ACleanRunAtTheLimitsPasses) {
  EXPECT_TRUE(SurveyRunFailures(CleanReport()).empty()) << Only(SurveyRunFailures(CleanReport()));
}

TEST(SurveyPass, EachCriterionFailsOnItsOwn) {
  struct Case {
    const char* name;
    void (*spoil)(json&);
    const char* reason;
  };
  const Case cases[] = {
      {"end", [](json& r) { r["end_reason"] = "time_limit"; },
       "ended time_limit, not survey_complete"},
      {"coverage", [](json& r) { r["survey"]["coverage_fraction"] = 0.949; },
       "coverage 0.949 < 0.95"},
      {"nrmse", [](json& r) { r["survey"]["map_nrmse"] = 0.151; }, "map NRMSE 0.151 > 0.15"},
      {"source", [](json& r) { r["survey"]["source_errors_m"][1] = 0.2; },
       "source 1 0.2 m from the nearest estimate (> 0.15)"},
      {"unlocated", [](json& r) { r["survey"]["source_errors_m"][0] = nullptr; },
       "source 0 not located"},
      {"obstacle", [](json& r) { r["agents"][1]["obstacle_contacts"] = 3; }, "3 obstacle contacts"},
      {"wall", [](json& r) { r["agents"][0]["wall_contacts"] = 1; }, "1 wall contacts"},
      {"brownout", [](json& r) { r["agents"][0]["brownouts"] = 249; }, "249 brown-outs"},
      {"lost", [](json& r) { r["survey"]["agents_lost"] = 1; }, "1 agents lost"},
      {"retrieved", [](json& r) { r["survey"]["agents_retrieved"] = 1; },
       "1 of 2 agents retrieved"},
      {"missing", [](json& r) { r["survey"].erase("map_nrmse"); },
       "no survey.map_nrmse in report.json"},
  };
  for (const Case& c : cases) {
    json r = CleanReport();
    c.spoil(r);
    EXPECT_EQ(Only(SurveyRunFailures(r)), c.reason) << c.name;
  }
}

TEST(SurveyPass, ASourceOffAtTheEndIsNotJudged) {
  json r = CleanReport();
  r["survey"]["source_errors_m"][0] = 0.9;  // a leak that stopped before the end
  r["survey"]["sources_active_at_end"][0] = false;
  EXPECT_TRUE(SurveyRunFailures(r).empty()) << Only(SurveyRunFailures(r));
}

TEST(SurveyPass, EveryFailingCriterionIsListed) {
  json r = CleanReport();
  r["end_reason"] = "batteries_empty";
  r["survey"]["coverage_fraction"] = 0.5;
  r["agents"][0]["brownouts"] = 2;
  EXPECT_EQ(SurveyRunFailures(r).size(), 3u);
}

TEST(SurveyPass, AnEmptyReportFailsEveryCriterion) {
  // a run that died before writing anything: nothing is taken as passing by default
  EXPECT_GE(SurveyRunFailures(json::object()).size(), 7u);
}

}  // namespace
}  // namespace swima::cli
