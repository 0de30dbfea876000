#pragma once
// Keeps the GMsrUKF's covariance honest when its models are wrong (issue 18): a talker above the
// ears, another head than the HRTF's, a room. Under such a mismatch the azimuth measurements are
// biased in a way that changes with the geometry, and a filter that believes its models keeps
// shrinking its covariance below the error it actually makes (NEES 19 to 63 where 2 is
// consistent), until the head translates, every hypothesis is many sigmas off and the outlier
// gate refuses the very source it tracks.
// The innovations tell: under the filter's own models a window's innovation nu has variance
// S = P_zz + R (P_zz the hypothesis's predicted azimuth variance, R the likelihood component's).
// This tracks the posterior-weighted nu^2 with an exponential memory of `memory` windows and,
// when the innovations are larger than the filter predicts, gives the factor
// lambda = (C_nu - R) / P_zz >= 1 by which the predicted covariances must grow to explain them
// (the adaptive fading-memory filter; Xia, Rao, Ying & Shen, 1994). With consistent or
// conservative measurements (R above the actual error, as the likelihood's width floor makes
// it on the paper's condition) lambda stays 1 and nothing changes.
namespace binloc {

class InnovationConsistency {
 public:
  /// memory: windows of the exponential average (> 0); max_inflation: largest lambda per window.
  InnovationConsistency(double memory, double max_inflation);

  void clear();
  /// Starts a window's statistics.
  void beginWindow();
  /// One (hypothesis, component) pair of the window, with its share of the posterior weight.
  /// `front`: the hypothesis is in front of the interaural axis (x > 0); a drift of the lateral
  /// angle moves the azimuth of front and back hypotheses in opposite senses.
  void addPair(double weight, double innovation, double innovation_var, double measurement_var, bool front);
  /// Folds the window into the averages (when the pairs carried weight).
  void endWindow();
  /// The factor for the next window's predicted covariances, >= 1.
  double inflation() const { return inflation_; }
  /// Variance, rad^2, of the bearing random walk the next window's hypotheses need (0 unless
  /// the innovations drift).
  double bearingWalkVariance() const { return bearing_walk_var_; }
  /// The drift has lasted half the memory: not one of the average's chance excursions, which
  /// last a few windows.
  bool drifting() const { return drift_windows_ >= 0.5 / rate_; }

 private:
  double rate_, max_inflation_;
  double w_ = 0.0, nu2_ = 0.0, pzz_ = 0.0, r_ = 0.0;  // the window's weighted sums
  double u_ = 0.0, s_ = 0.0;  // the window's weighted sums: signed normalised innovation (lateral sense), S
  double avg_nu2_ = 0.0, avg_u_ = 0.0;
  bool started_ = false;
  double inflation_ = 1.0, bearing_walk_var_ = 0.0;
  int drift_windows_ = 0;  // consecutive windows with a drift
};

}  // namespace binloc
