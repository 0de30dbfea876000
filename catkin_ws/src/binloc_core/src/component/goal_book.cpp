#include "binloc/component/goal_book.h"

namespace binloc {
namespace component {

GoalOutcome goalOutcome(const ActivityEvent& event, const std::string& interrupt_reason) {
  GoalOutcome o;
  if (event.end == ActivityEnd::kSucceeded) {
    o.verdict = GoalOutcome::Verdict::kSucceeded;
    o.text = "entropy below the goal's threshold";
    o.detail = event.exception.detail;
  } else if (event.end == ActivityEnd::kFailed) {
    o.verdict = GoalOutcome::Verdict::kAborted;
    o.text = std::string(event.exception.name()) + ": " + event.exception.detail;
    o.detail = event.exception.detail;
  } else {
    o.verdict = GoalOutcome::Verdict::kCanceled;
    o.text = interrupt_reason.empty() ? "interrupted" : interrupt_reason;
    o.detail = o.text;
  }
  return o;
}

}  // namespace component
}  // namespace binloc
