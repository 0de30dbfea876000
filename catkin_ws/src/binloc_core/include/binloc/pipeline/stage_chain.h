#pragma once
// The one chain of stages behind the robot's component, binloc_replay and binloc_sim, so that a
// figure from the replay or the simulator measures the code that runs on the robot. One step per
// analysis window:
//   stage 1 (AzimuthEstimator) on the window's audio -> its likelihood approximated by a small
//   mixture -> stage 2 (GmSrUkf) predicted by the head's motion since the previous window, then
//   updated with that mixture when stage 1 hears the source.
//
// When to predict. A window's filter step is at the window's time t, the time of its centre
// sample, where the front end gives the head pose (in a fixed frame: odom, or the world). The
// filter is predicted by the motion between the previous step's pose and this one (expressed in
// the previous head frame) over the time between them, BEFORE this window's update, since the
// update's likelihood is in this window's head frame; nothing is predicted on the first window
// (nor on the first after reset()): there is no previous pose, and no posterior yet either.
// Why the centre: stage 1 hears the whole window, through a head that moves during it, and the
// azimuth its likelihood peaks at is the source's as seen from the head of the window's centre
// (to first order in the motion); the window's update belongs in that head frame, with that
// pose and time. A step labelled with the window's end instead (binloc_sim did: predicted to
// the end-of-window pose and scored against the end-of-window truth) holds a posterior that the
// updates keep in the centre's frame: it trailed the truth by half a window of head rotation
// (0.7 deg at the rotation strategy's 0.5 rad/s, more than half of that strategy's azimuth error in
// the paper Monte Carlo). The component and the replay already stepped at the centre.
// A window whose time is not after the previous step's (the audio clock went back: a capture
// restart) predicts nothing and becomes the next step's reference.
//
// Storage is reserved at construction: analyse(), assimilate() and step() do not allocate.
#include <cstddef>

#include "binloc/common/gaussian_mixture.h"
#include "binloc/common/pose2.h"
#include "binloc/filter/filter_params.h"
#include "binloc/filter/gm_sr_ukf.h"
#include "binloc/filter/likelihood_mixture.h"
#include "binloc/hrtf/hrtf_set.h"
#include "binloc/likelihood/azimuth_estimator.h"
#include "binloc/likelihood/params.h"
#include "binloc/pipeline/window_refusal.h"

namespace binloc {

class StageChain {
 public:
  /// The audio must be at hrtf.sampleRate(). Throws std::invalid_argument naming the stage and
  /// the parameter when one is bad.
  StageChain(const HrtfSet& hrtf, const LikelihoodParams& likelihood, const FilterParams& filter);

  /// Stage 1 on one window of windowFrames() interleaved stereo frames (left first); counts a
  /// refused window by its cause.
  const WindowResult& analyse(const float* interleaved_stereo);
  /// Stage 2 for the window analyse() last saw, at its time t (s) with the head at `head` in a
  /// fixed frame: predict (see the top of this file), then update when stage 1 heard the source.
  /// A front end that has no head pose for a window skips this call: the next one then predicts
  /// over both windows' motion.
  void assimilate(double t, const Pose2& head);
  /// One window: analyse(), then assimilate().
  const WindowResult& step(const float* interleaved_stereo, double t, const Pose2& head);
  /// Forgets the posterior and the previous pose (the filter self-initialises again); stage 1
  /// keeps its noise estimate.
  void reset();

  size_t windowFrames() const { return estimator_.windowFrames(); }
  /// Seconds of audio in one window: the step period of consecutive windows.
  double windowPeriod() const { return window_period_; }

  /// The last assimilated window's likelihood mixture (empty when stage 1 did not hear the source).
  const LikelihoodMixture& mixture() const { return mixture_; }
  const GmSrUkf& filter() const { return filter_; }
  const Mixture& hypotheses() const { return filter_.hypotheses(); }
  bool initialised() const { return filter_.initialised(); }
  /// Moment-matched posterior of the source in the head frame of the last step; only when initialised().
  Gaussian2 estimate() const { return filter_.momentMatched(); }
  /// Of estimate(), nats; NaN before initialisation.
  double entropy() const { return filter_.entropy(); }
  const RefusedWindows& refusedWindows() const { return refused_; }
  /// Why stage 1 refused the window analyse() last saw (kNone: it did not).
  WindowRefusal lastRefusal() const { return last_refusal_; }
  /// Windows analysed so far.
  size_t windows() const { return windows_; }

 private:
  AzimuthEstimator estimator_;
  GmSrUkf filter_;
  double window_period_;
  const WindowResult* window_ = nullptr;  // the estimator's result of the last analyse()
  LikelihoodMixture mixture_;
  RefusedWindows refused_;
  WindowRefusal last_refusal_ = WindowRefusal::kNone;
  size_t windows_ = 0;
  bool have_previous_ = false;
  double previous_t_ = 0.0;
  Pose2 previous_head_;
};

}  // namespace binloc
