#include "binloc/component/goal_book.h"

namespace binloc {
namespace component {

GoalOutcome goalOutcome(const ActivityEvent& event, const std::string& interrupt_reason) {
  GoalOutcome o;
  if (event.end == ActivityEnd::succeeded) {
    o.verdict = GoalOutcome::Verdict::succeeded;
    o.text = "entropy below the goal's threshold";
    o.detail = event.exception.detail;
  } else if (event.end == ActivityEnd::failed) {
    o.verdict = GoalOutcome::Verdict::aborted;
    o.text = std::string(event.exception.name()) + ": " + event.exception.detail;
    o.detail = event.exception.detail;
  } else {
    o.verdict = GoalOutcome::Verdict::canceled;
    o.text = interrupt_reason.empty() ? "interrupted" : interrupt_reason;
    o.detail = o.text;
  }
  return o;
}

}  // namespace component
}  // namespace binloc
