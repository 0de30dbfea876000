// The chain of stages: when it predicts (by the motion between consecutive window poses, over
// the time between them, before the update), what a window without a pose or with an earlier
// time does, and how it counts the windows stage 1 refuses. The prediction is checked against
// the filter's documented motion model computed here by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "binloc/rt/angles.h"
#include "binloc/pipeline/stage_chain.h"
#include "binloc/render/binaural_renderer.h"
#include "binloc/render/signal_source.h"

using namespace binloc;

namespace {

const HrtfSet& kemar() {
  static const HrtfSet set = HrtfSet::load(kDefaultSofaPath, 1.0);
  return set;
}

FilterParams filterParams() {
  FilterParams p;
  p.source_motion_density = 0.01;  // m^2/s: so that the prediction's time interval shows
  return p;
}

// Windows of band noise from a source 2 m away at 40 deg, heard by a still head.
class Windows {
 public:
  explicit Windows(size_t frames)
      : renderer_(kemar(), kemar().sampleRate(),
                  std::make_unique<BandNoiseSource>(kemar().sampleRate(), 1000.0, 1000.0, 7)),
        samples_(2 * frames) {}
  const float* heard() {
    const Eigen::Vector2d s(2.0 * std::cos(deg2rad(40.0)), 2.0 * std::sin(deg2rad(40.0)));
    renderer_.render(s, s, samples_.data(), samples_.size() / 2);
    return samples_.data();
  }
  const float* filled(float value) {
    std::fill(samples_.begin(), samples_.end(), value);
    return samples_.data();
  }

 private:
  BinauralRenderer renderer_;
  std::vector<float> samples_;
};

// The filter's motion model (gm_sr_ukf.h): s' = R(-dphi) (s - d), covariance R(-dphi) P R(dphi)
// plus the isotropic translation noise and the yaw noise along the tangent at the moved mean.
void expectPredicted(const Mixture& before, const Mixture& after, const Pose2& motion, double dt,
                     const FilterParams& p) {
  ASSERT_EQ(after.size(), before.size());
  const Eigen::Matrix2d rot = motion.rotation().transpose();
  const double translation =
      p.odometry_translation_variance * std::hypot(motion.x, motion.y) + p.source_motion_density * dt;
  const double yaw = p.odometry_rotation_variance * std::abs(motion.yaw);
  for (size_t i = 0; i < before.size(); ++i) {
    const Eigen::Vector2d m = rot * (before[i].gaussian.mean - motion.translation());
    const Eigen::Vector2d tangent(m.y(), -m.x());
    const Eigen::Matrix2d cov = rot * before[i].gaussian.cov * rot.transpose() +
                                translation * Eigen::Matrix2d::Identity() + yaw * tangent * tangent.transpose();
    EXPECT_EQ(after[i].weight, before[i].weight) << "hypothesis " << i;
    EXPECT_NEAR((after[i].gaussian.mean - m).norm(), 0.0, 1e-12) << "hypothesis " << i;
    EXPECT_NEAR((after[i].gaussian.cov - cov).norm(), 0.0, 1e-12 * cov.norm()) << "hypothesis " << i;
  }
}

}  // namespace

TEST(StageChain, PredictsByTheMotionBetweenTheWindowPosesOverTheTimeBetweenThem) {
  const FilterParams params = filterParams();
  StageChain chain(kemar(), LikelihoodParams{}, params);
  Windows windows(chain.windowFrames());
  const Pose2 first{0.4, -0.3, 0.7};  // in odom: the motion must come out in the head frame
  const WindowResult& r = chain.step(windows.heard(), 1.025, first);
  ASSERT_TRUE(r.active);
  ASSERT_TRUE(chain.initialised());
  const Mixture before = chain.hypotheses();

  // The next window has no head pose (a tf miss): analysed, not filtered.
  chain.analyse(windows.heard());
  EXPECT_EQ(chain.hypotheses().size(), before.size());
  // The one after is silent: refused by stage 1, so the filter only predicts, from the last
  // filtered window's pose and time.
  const Pose2 motion{0.12, -0.05, 0.3};
  chain.step(windows.filled(0.0f), 1.125, first.compose(motion));
  EXPECT_TRUE(chain.mixture().empty());
  expectPredicted(before, chain.hypotheses(), motion, 0.1, params);
}

TEST(StageChain, UpdatesWithTheMixtureOfTheWindowAfterThePrediction) {
  StageChain chain(kemar(), LikelihoodParams{}, filterParams());
  Windows windows(chain.windowFrames());
  chain.step(windows.heard(), 0.025, Pose2{});
  const Mixture before = chain.hypotheses();
  const Pose2 turn{0.0, 0.0, 0.2};
  const WindowResult& r = chain.step(windows.heard(), 0.075, turn);
  ASSERT_TRUE(r.active);
  const LikelihoodMixture expected = approximateLikelihood(r.azimuth, r.log_likelihood, filterParams().likelihood);
  ASSERT_EQ(chain.mixture().count, expected.count);
  for (int j = 0; j < expected.count; ++j) {
    EXPECT_EQ(chain.mixture().components[j].mean, expected.components[j].mean);
    EXPECT_EQ(chain.mixture().components[j].sigma, expected.components[j].sigma);
  }
  // The same filter, predicted by hand and updated with that mixture, holds the same posterior.
  GmSrUkf reference(filterParams());
  reference.initialise(before);
  reference.predict(turn, 0.05);
  reference.update(expected);
  ASSERT_EQ(chain.hypotheses().size(), reference.hypotheses().size());
  for (size_t i = 0; i < reference.hypotheses().size(); ++i) {
    EXPECT_NEAR(chain.hypotheses()[i].weight, reference.hypotheses()[i].weight, 1e-12);
    EXPECT_NEAR((chain.hypotheses()[i].gaussian.mean - reference.hypotheses()[i].gaussian.mean).norm(), 0.0, 1e-9);
  }
}

TEST(StageChain, AWindowNotLaterThanThePreviousOnePredictsNothingAndBecomesTheReference) {
  const FilterParams params = filterParams();
  StageChain chain(kemar(), LikelihoodParams{}, params);
  Windows windows(chain.windowFrames());
  chain.step(windows.heard(), 2.0, Pose2{});
  const Mixture before = chain.hypotheses();
  // The audio clock went back (a capture restart): the head moved, but over no known time.
  const Pose2 moved{0.1, 0.0, 0.2};
  chain.step(windows.filled(0.0f), 1.0, moved);
  ASSERT_EQ(chain.hypotheses().size(), before.size());
  for (size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(chain.hypotheses()[i].gaussian.mean, before[i].gaussian.mean);
    EXPECT_EQ(chain.hypotheses()[i].gaussian.cov, before[i].gaussian.cov);
  }
  const Pose2 motion{0.0, 0.05, -0.1};
  chain.step(windows.filled(0.0f), 1.05, moved.compose(motion));
  expectPredicted(before, chain.hypotheses(), motion, 0.05, params);
}

TEST(StageChain, CountsTheRefusedWindowsByCause) {
  StageChain chain(kemar(), LikelihoodParams{}, filterParams());
  Windows windows(chain.windowFrames());
  chain.step(windows.heard(), 0.025, Pose2{});
  const size_t hypotheses = chain.hypotheses().size();
  const float* heard = windows.heard();
  std::vector<float> nan(heard, heard + 2 * chain.windowFrames());
  nan[301] = std::numeric_limits<float>::quiet_NaN();
  chain.step(nan.data(), 0.075, Pose2{});
  chain.step(windows.filled(0.0f), 0.125, Pose2{});   // digital silence
  chain.step(windows.filled(0.25f), 0.175, Pose2{});  // a DC offset: no energy in the band
  chain.step(windows.filled(std::numeric_limits<float>::infinity()), 0.225, Pose2{});
  EXPECT_EQ(chain.windows(), 5u);
  EXPECT_EQ(chain.refusedWindows().nonfinite, 2u);
  EXPECT_EQ(chain.refusedWindows().silent, 2u);
  EXPECT_EQ(chain.hypotheses().size(), hypotheses) << "refused windows only predict (here by no motion)";
  EXPECT_EQ(chain.filter().health().total(), 0u);
}

TEST(StageChain, ResetForgetsThePosteriorAndTheWindowPeriodIsTheWindowsAudio) {
  StageChain chain(kemar(), LikelihoodParams{}, filterParams());
  EXPECT_EQ(chain.windowPeriod(), static_cast<double>(chain.windowFrames()) / kemar().sampleRate());
  EXPECT_NEAR(chain.windowPeriod(), LikelihoodParams{}.window_s, 0.5 / kemar().sampleRate());
  Windows windows(chain.windowFrames());
  chain.step(windows.heard(), 0.025, Pose2{});
  ASSERT_TRUE(chain.initialised());
  chain.reset();
  EXPECT_FALSE(chain.initialised());
  EXPECT_TRUE(std::isnan(chain.entropy()));
  chain.step(windows.heard(), 0.075, Pose2{0.5, 0.0, 1.0});
  EXPECT_TRUE(chain.initialised()) << "it self-initialises from the next active window";
}

TEST(StageChain, AssimilatingBeforeAnyWindowIsAnError) {
  StageChain chain(kemar(), LikelihoodParams{}, filterParams());
  EXPECT_THROW(chain.assimilate(0.025, Pose2{}), std::logic_error);
}
