#pragma once
// The component's pipeline made of the library's stages: AzimuthEstimator (stage 1),
// GmSrUkf (stage 2) and Controller (stage 3). It only moves values between their types and the
// ports; no maths of its own. Storage is reserved at construction (grid-sized vectors,
// fixed-capacity likelihood mixture), so that the periodic path does not allocate.
#include <memory>
#include <string>
#include <vector>

#include "binloc/component/pipeline.h"
#include "binloc/control/controller.h"
#include "binloc/control/controller_params.h"
#include "binloc/filter/filter_params.h"
#include "binloc/filter/gm_sr_ukf.h"
#include "binloc/filter/likelihood_mixture.h"
#include "binloc/hrtf/hrtf_set.h"
#include "binloc/likelihood/azimuth_estimator.h"
#include "binloc/likelihood/params.h"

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
  std::size_t windowFrames() const override { return estimator_->windowFrames(); }
  std::vector<std::string> strategies() const override;

  void estimate(const float* interleaved, LikelihoodPort& out) override;
  void filter(const Pose2& head_motion, double dt, const LikelihoodPort& likelihood, PosteriorPort& out) override;
  void resetFilter() override { filter_.reset(); }
  void selectStrategy(const char* name) override { controller_.setStrategy(name); }
  void control(const JointArray& joints, CommandPort& out) override;
  void resetControl() override { controller_.reset(); }

  const GmSrUkf& gmSrUkf() const { return filter_; }

 private:
  MathsConfig config_;
  HrtfSet hrtf_;
  std::unique_ptr<AzimuthEstimator> estimator_;
  GmSrUkf filter_;
  Controller controller_;
  std::vector<double> azimuth_, log_likelihood_;  // the window's grid, for approximateLikelihood
  LikelihoodMixture mixture_;
  std::array<int, kMaxHypotheses> order_{};
};

}  // namespace component
}  // namespace binloc
