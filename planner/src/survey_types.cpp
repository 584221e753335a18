#include "swima/planner/survey_types.h"

#include "geom/shapes.h"

namespace swima::planner {

using geom::Vec2;

SurveyDef MakeDefaultSurveyDef() {
  SurveyDef survey;
  // MakeDefaultPondDef()'s rounded rectangle (4 m x 3 m, corner radius 0.4 m) less 0.1 m
  survey.region = geom::CcwPolygon(geom::MakeRoundedRectangle(Vec2{2.0, 1.5}, 3.8, 2.8, 0.3, 8));
  survey.swath_m = 0.12;
  return survey;
}

const char* PlanStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return "ok";
    case PlanStatus::kPartial:
      return "partial";
    case PlanStatus::kNoSolution:
      return "no_solution";
    case PlanStatus::kInvalidStart:
      return "invalid_start";
  }
  return "?";
}

}  // namespace swima::planner
