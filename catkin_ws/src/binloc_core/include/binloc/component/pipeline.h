#pragma once
// What the component needs from the maths (stages 1 to 3), as one interface, so that the
// component's logic (codels, exceptions, timing) is tested with a scripted pipeline and runs
// with the real one (maths_pipeline.h). Every call below is on the task thread and, after the
// first calls, must not allocate.
#include <cstddef>
#include <string>
#include <vector>

#include "binloc/common/joints.h"
#include "binloc/common/pose2.h"
#include "binloc/component/ports.h"

namespace binloc {
namespace component {

class Pipeline {
 public:
  virtual ~Pipeline() = default;

  virtual double sampleRate() const = 0;
  /// Frames of one stage-1 analysis window.
  virtual std::size_t windowFrames() const = 0;
  /// The strategies select() accepts.
  virtual std::vector<std::string> strategies() const = 0;

  /// Stage 1 on one window of interleaved stereo frames; fills `out` except its header.
  virtual void estimate(const float* interleaved, LikelihoodPort* out) = 0;
  /// Stage 2 for the window last estimated, whose centre is at time t (s), with the head at
  /// `head_in_odom` then: predicts by the head motion since the previous filtered window, then
  /// updates when stage 1 heard the source (the chain's rule, binloc/pipeline/stage_chain.h);
  /// fills `out` except its header and head pose. A window without a head pose is not filtered.
  virtual void filter(double t, const Pose2& head_in_odom, PosteriorPort* out) = 0;
  /// Forgets the posterior and the previous window (it self-initialises again).
  virtual void resetFilter() = 0;

  /// Selects a strategy by name (one of strategies()).
  virtual void selectStrategy(const char* name) = 0;
  /// Stage 3: the command for the next control period, from the current posterior;
  /// `joints` is the head's joint state (positions, rad). Fills `out` except its header.
  virtual void control(const JointArray& joints, CommandPort* out) = 0;
  /// Forgets the controller's memory (previous command, for the acceleration limits).
  virtual void resetControl() = 0;
};

}  // namespace component
}  // namespace binloc
