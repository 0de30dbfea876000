#include "binloc/component/activity.h"

namespace binloc {
namespace component {

const char* codelStateName(CodelState state) {
  switch (state) {
    case CodelState::kEther:
      return "ether";
    case CodelState::kStart:
      return "start";
    case CodelState::kExec:
      return "exec";
    case CodelState::kStop:
      return "stop";
  }
  return "?";
}

const char* activityEndName(ActivityEnd end) {
  switch (end) {
    case ActivityEnd::kNone:
      return "none";
    case ActivityEnd::kSucceeded:
      return "succeeded";
    case ActivityEnd::kFailed:
      return "failed";
    case ActivityEnd::kInterrupted:
      return "interrupted";
  }
  return "?";
}

void Activity::request(std::uint32_t instance) {
  pending_ = instance;
  if (running()) interrupt_ = true;
}

void Activity::interrupt() {
  pending_ = 0;
  if (running()) interrupt_ = true;
}

Activity::Step Activity::step(ActivityCodels& codels) {
  Step step;
  if (interrupt_ && (state_ == CodelState::kStart || state_ == CodelState::kExec)) {
    end_ = ActivityEnd::kInterrupted;
    state_ = CodelState::kStop;
  }
  interrupt_ = false;
  switch (state_) {
    case CodelState::kEther:
      if (pending_ == 0) return step;
      instance_ = pending_;
      pending_ = 0;
      end_ = ActivityEnd::kNone;
      exception_.clear();
      step.started = instance_;
      state_ = codels.startCodel();
      break;
    case CodelState::kStart:  // a start codel that yielded start again runs once more
      state_ = codels.startCodel();
      break;
    case CodelState::kExec:
      state_ = codels.execCodel();
      break;
    case CodelState::kStop:
      codels.stopCodel();
      step.ended = instance_;
      step.end = end_ == ActivityEnd::kNone ? ActivityEnd::kSucceeded : end_;
      step.exception = exception_;
      state_ = CodelState::kEther;
      instance_ = 0;
      break;
  }
  return step;
}

}  // namespace component
}  // namespace binloc
