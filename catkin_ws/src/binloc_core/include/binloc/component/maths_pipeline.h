#pragma once
// The component's pipeline made of the library's stages: the chain of stages 1 and 2 that the
// replay and the simulator run too (StageChain) and the Controller (stage 3). It only moves
// values between their types and the ports; no maths of its own. Storage is reserved at
// construction, so that the periodic path does not allocate.
#include <string>
#include <vector>

#include "binloc/component/pipeline.h"
#include "binloc/control/controller.h"
#include "binloc/control/controller_params.h"
#include "binloc/filter/filter_params.h"
#include "binloc/filter/gm_sr_ukf.h"
#include "binloc/hrtf/hrtf_set.h"
#include "binloc/likelihood/params.h"
#include "binloc/pipeline/stage_chain.h"

namespace binloc {
namespace component {

struct MathsConfig {
  std::string hrtf_path = kDefaultSofaPath;
  double grid_step_deg = 1.0;
  double sample_rate = 44100.0;  // of the audio; the HRIRs are resampled to it
  LikelihoodParams likelihood;
  FilterParams filter;
  ControllerParams control;  // control.period must be the control task's period
  /// Weight on the far side of the interaural axis under which front/back counts as resolved.
  double front_back_resolved_weight = 0.01;
};

class MathsPipeline : public Pipeline {
 public:
  /// Loads the HRTF and builds the three stages; throws std::runtime_error or
  /// std::invalid_argument with the stage's message on a bad file or parameter.
  explicit MathsPipeline(const MathsConfig& config);

  double sampleRate() const override { return config_.sample_rate; }
  std::size_t windowFrames() const override { return chain_.windowFrames(); }
  std::vector<std::string> strategies() const override;

  void estimate(const float* interleaved, LikelihoodPort* out) override;
  void filter(double t, const Pose2& head_in_odom, PosteriorPort* out) override;
  void resetFilter() override { chain_.reset(); }
  void selectStrategy(const char* name) override { controller_.setStrategy(name); }
  void control(const JointArray& joints, CommandPort* out) override;
  void resetControl() override { controller_.reset(); }

  const GmSrUkf& gmSrUkf() const { return filter_; }

 private:
  MathsConfig config_;
  HrtfSet hrtf_;
  StageChain chain_;
  const GmSrUkf& filter_;  // the chain's, read by the posterior port and by stage 3
  Controller controller_;
  std::array<int, kMaxHypotheses> order_{};
};

}  // namespace component
}  // namespace binloc
