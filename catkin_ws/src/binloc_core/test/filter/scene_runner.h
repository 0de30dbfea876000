#pragma once
// Runs the GmSrUkf over a scene (a static source in the world, a head trajectory) at 20 Hz with
// a pluggable measurement (synthetic likelihoods, or stage 1 on rendered audio), and measures
// what the scene tests assert: the front/back split, the range and the NEES.
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "binloc/rt/angles.h"
#include "binloc/common/pose2.h"
#include "binloc/filter/gm_sr_ukf.h"
#include "binloc/filter/likelihood_mixture.h"

namespace binloc {
namespace scene {

constexpr double kStep = 0.05;  // 20 Hz

struct Scene {
  Eigen::Vector2d source_world;
  std::function<Pose2(double)> head;  // head pose in the world at time t
  double duration = 4.0;
  double nees_window = 1.0;  // the NEES is averaged over the last nees_window seconds
};

struct Outcome {
  double wrong_side_weight = 1.0;  // weight of the hypotheses on the other side of the interaural axis
  double best_range = 0.0;         // range of the most probable hypothesis
  double true_range = 0.0;
  double mean_nees = 0.0;  // of the moment-matched Gaussian, over the last nees_window seconds
  int hypotheses = 0;
  bool initialised = false;
  FilterHealth health;  // the numerical faults the filter met
};

/// One analysis window (t0, t1] and the true source position in the head frame at its start,
/// centre and end. A window's likelihood describes its centre: the filter's step time.
struct Window {
  double t0, t1;
  Eigen::Vector2d start, centre, end;
};
using Measure = std::function<LikelihoodMixture(const Window&)>;
/// Fault injection: called at step k (1-based) with the filter, the head motion and the
/// likelihood it is about to be given, which it may corrupt.
using Fault = std::function<void(int k, GmSrUkf& filter, Pose2& motion, LikelihoodMixture& likelihood)>;

/// What the filter says at one time, against the truth.
inline Outcome measureOutcome(const GmSrUkf& filter, const Eigen::Vector2d& truth, double nees_sum, int nees_count) {
  Outcome out;
  out.true_range = truth.norm();
  out.initialised = filter.initialised();
  out.health = filter.health();
  if (!out.initialised) return out;
  out.mean_nees = nees_sum / std::max(nees_count, 1);
  out.hypotheses = static_cast<int>(filter.hypotheses().size());
  out.wrong_side_weight = 0.0;
  for (const Hypothesis& h : filter.hypotheses())
    if ((h.gaussian.mean.x() > 0.0) != (truth.x() > 0.0)) out.wrong_side_weight += h.weight;
  out.best_range = filter.hypotheses()[filter.mostProbable()].gaussian.mean.norm();
  return out;
}

/// Runs the scene and reports the outcome at each checkpoint time (ascending; default: the
/// end), the NEES averaged over the nees_window seconds before each. With `odometry_rng`, the
/// filter is given the head motion with the odometry error its process model assumes
/// (variances per metre / radian of params), the truth moving exactly. With `fault`, each
/// step's inputs pass through it first.
inline std::vector<Outcome> runCheckpoints(const Scene& sc, const FilterParams& params, const Measure& measure,
                                           std::vector<double> checkpoints, std::mt19937* odometry_rng = nullptr,
                                           const Fault& fault = nullptr) {
  GmSrUkf filter(params);
  std::vector<Outcome> outcomes;
  const int steps = static_cast<int>(std::lround(sc.duration / kStep));
  const auto truth = [&](double t) { return sc.head(t).inverseTransform(sc.source_world); };
  const auto stepOf = [](double t) { return static_cast<int>(std::lround(t / kStep)); };
  size_t next = 0;
  double nees_sum = 0.0;
  int nees_count = 0;
  Pose2 previous = sc.head(0.0);
  for (int k = 1; k <= steps && next < checkpoints.size(); ++k) {
    const Window w{(k - 1) * kStep, k * kStep, truth((k - 1) * kStep), truth((k - 0.5) * kStep), truth(k * kStep)};
    const Pose2 pose = sc.head((k - 0.5) * kStep);
    Pose2 motion = Pose2::between(previous, pose);
    if (odometry_rng) {
      std::normal_distribution<double> n01;
      const double sigma_t = std::sqrt(params.odometry_translation_variance * motion.translation().norm());
      const double sigma_r = std::sqrt(params.odometry_rotation_variance * std::abs(motion.yaw));
      motion = Pose2{motion.x + sigma_t * n01(*odometry_rng), motion.y + sigma_t * n01(*odometry_rng),
                     motion.yaw + sigma_r * n01(*odometry_rng)};
    }
    LikelihoodMixture likelihood = measure(w);
    if (fault) fault(k, filter, motion, likelihood);
    filter.predict(motion, kStep);
    filter.update(likelihood);
    previous = pose;
    if (k > stepOf(checkpoints[next] - sc.nees_window) && filter.initialised()) {
      const Gaussian2 g = filter.momentMatched();
      const Eigen::Vector2d e = w.centre - g.mean;
      nees_sum += e.dot(g.cov.ldlt().solve(e));
      ++nees_count;
    }
    if (k == stepOf(checkpoints[next])) {
      outcomes.push_back(measureOutcome(filter, w.centre, nees_sum, nees_count));
      nees_sum = 0.0;
      nees_count = 0;
      ++next;
    }
  }
  return outcomes;
}

inline Outcome run(const Scene& sc, const FilterParams& params, const Measure& measure,
                   std::mt19937* odometry_rng = nullptr, const Fault& fault = nullptr) {
  return runCheckpoints(sc, params, measure, {sc.duration}, odometry_rng, fault).back();
}

/// The synthetic measurement: the exact model the filter assumes, a bump at the noisy true
/// azimuth z and an equal one at its front/back mirror, log( N(theta; z, s^2) +
/// N(theta; mirror(z), s^2) ) on a 1-degree grid, z = true + N(0, s^2), s = 3 deg.
inline Measure syntheticMeasure(std::mt19937& rng) {
  return [&rng](const Window& w) {
    const double sigma = deg2rad(3.0);  // per-window azimuth noise, and the likelihood's width
    std::normal_distribution<double> noise(0.0, sigma);
    const double z = wrapAngle(std::atan2(w.centre.y(), w.centre.x()) + noise(rng));
    std::vector<double> grid, ll;
    for (int d = -180; d < 180; ++d) {
      const double t = deg2rad(d);
      const double a = angleDiff(t, z), b = angleDiff(t, frontBackMirror(z));
      grid.push_back(t);
      ll.push_back(std::log(std::exp(-0.5 * a * a / (sigma * sigma)) + std::exp(-0.5 * b * b / (sigma * sigma))));
    }
    return approximateLikelihood(grid, ll, LikelihoodMixtureParams{});
  };
}

// Head trajectories of the scene tests.
inline std::function<Pose2(double)> staticHead() {
  return [](double) { return Pose2{}; };
}
/// Turns by `angle` at a constant rate between t0 and t1, still otherwise.
inline std::function<Pose2(double)> rotation(double angle, double t0, double t1) {
  return [=](double t) { return Pose2{0.0, 0.0, angle * std::clamp((t - t0) / (t1 - t0), 0.0, 1.0)}; };
}
/// Slides along its own interaural axis (+y) by `distance` between t0 and t1.
inline std::function<Pose2(double)> lateral(double distance, double t0, double t1) {
  return [=](double t) { return Pose2{0.0, distance * std::clamp((t - t0) / (t1 - t0), 0.0, 1.0), 0.0}; };
}
/// Still until t_turn0, turns by `angle` until t_turn1, then slides by `distance` along its
/// (turned) interaural axis until t_slide, still afterwards.
inline std::function<Pose2(double)> stillTurnSlide(double t_turn0, double t_turn1, double angle, double t_slide,
                                                   double distance) {
  return [=](double t) {
    const double a = angle * std::clamp((t - t_turn0) / (t_turn1 - t_turn0), 0.0, 1.0);
    const double d = distance * std::clamp((t - t_turn1) / (t_slide - t_turn1), 0.0, 1.0);
    return Pose2{-std::sin(angle) * d, std::cos(angle) * d, a};
  };
}

}  // namespace scene
}  // namespace binloc
