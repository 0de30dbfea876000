#include "binloc/component/activity.h"

namespace binloc {
namespace component {

const char* codelStateName(CodelState state) {
  switch (state) {
    case CodelState::ether:
      return "ether";
    case CodelState::start:
      return "start";
    case CodelState::exec:
      return "exec";
    case CodelState::stop:
      return "stop";
  }
  return "?";
}

const char* activityEndName(ActivityEnd end) {
  switch (end) {
    case ActivityEnd::none:
      return "none";
    case ActivityEnd::succeeded:
      return "succeeded";
    case ActivityEnd::failed:
      return "failed";
    case ActivityEnd::interrupted:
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
  if (interrupt_ && (state_ == CodelState::start || state_ == CodelState::exec)) {
    end_ = ActivityEnd::interrupted;
    state_ = CodelState::stop;
  }
  interrupt_ = false;
  switch (state_) {
    case CodelState::ether:
      if (pending_ == 0) return step;
      instance_ = pending_;
      pending_ = 0;
      end_ = ActivityEnd::none;
      exception_.clear();
      step.started = instance_;
      state_ = codels.startCodel();
      break;
    case CodelState::start:  // a start codel that yielded start again runs once more
      state_ = codels.startCodel();
      break;
    case CodelState::exec:
      state_ = codels.execCodel();
      break;
    case CodelState::stop:
      codels.stopCodel();
      step.ended = instance_;
      step.end = end_ == ActivityEnd::none ? ActivityEnd::succeeded : end_;
      step.exception = exception_;
      state_ = CodelState::ether;
      instance_ = 0;
      break;
  }
  return step;
}

}  // namespace component
}  // namespace binloc
