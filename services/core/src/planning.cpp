#include "showme/core/planning.hpp"

namespace showme {

std::string_view to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSuccess:
      return "success";
    case PlanStatus::kNoIkSolution:
      return "no IK solution";
    case PlanStatus::kStartInCollision:
      return "start in collision";
    case PlanStatus::kGoalInCollision:
      return "goal in collision";
    case PlanStatus::kTimeout:
      return "timeout";
    case PlanStatus::kInvalidRequest:
      return "invalid request";
    case PlanStatus::kPlanningFailed:
      return "planning failed";
  }
  return "unknown status";
}

}  // namespace showme
