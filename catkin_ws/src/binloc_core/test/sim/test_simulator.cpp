// The closed loop end to end on a short fixed scenario (6 s of simulated time per run): the
// summary agrees with the truth, the records are consistent, runs are reproducible.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "binloc/sim/simulator.h"

using namespace binloc;

namespace {

const Scenario& shortScenario() {
  static const Scenario s = loadScenario(std::string(BINLOC_SCENARIO_DIR) + "/short_front_left.yaml");
  return s;
}

}  // namespace

TEST(Simulator, InfoGradientLocalisesTheSource) {
  Simulator sim(shortScenario(), "info_gradient", 11);
  EXPECT_NEAR(sim.filterPeriod(), 0.05, 1e-12);
  double first_entropy = NAN;
  int records = 0;
  const Summary s = sim.run([&](const StepRecord& r, const GmSrUkf& f) {
    ++records;
    // The truth in the record is the world source seen from the recorded head pose.
    EXPECT_NEAR((r.head.transform(r.source_in_head) - sim.sourceWorld()).norm(), 0.0, 1e-9);
    EXPECT_EQ(r.hypotheses, static_cast<int>(f.hypotheses().size()));
    if (r.initialised && std::isnan(first_entropy)) first_entropy = r.entropy;
  });
  EXPECT_EQ(records, 120);
  EXPECT_EQ(s.steps, 120);
  EXPECT_NEAR(s.source_range, 2.0, 1e-3);
  EXPECT_NEAR(s.source_azimuth, kPi / 3, 1e-3);
  EXPECT_TRUE(s.front_back_correct);
  EXPECT_LT(s.final_azimuth_error_deg, 5.0);
  EXPECT_LT(s.final_range_error_rel, 0.3);
  EXPECT_TRUE(std::isfinite(s.time_to_5deg_s));
  EXPECT_LT(s.final_entropy, first_entropy - 1.0);  // the posterior tightened
  EXPECT_GT(s.realtime_factor, 1.0);
}

TEST(Simulator, TheRecordedPosteriorDoesNotTrailTheTruthByHalfAWindow) {
  // The rotation strategy turns the head at a constant rate. Stage 1 hears each window through
  // the head of the window's centre, so the posterior lives in that head frame; recorded with
  // the head pose and time of the window's end (as binloc_sim did), it trailed the truth by
  // half a window of rotation (0.72 deg at 0.5 rad/s): the mean signed azimuth error once
  // converged was 0.43 to 0.87 deg per seed then, -0.29 to 0.15 deg now. Its mean over three
  // seeds must be well inside half the lag.
  const double period = Simulator(shortScenario(), "rotation", 1).filterPeriod();
  const double lag = shortScenario().controller.rotation_rate * 0.5 * period;
  double error_sum = 0.0;
  int scored = 0;
  for (uint64_t seed : {3, 5, 7}) {
    int k = 0;
    Simulator(shortScenario(), "rotation", seed).run([&](const StepRecord& r, const GmSrUkf&) {
      EXPECT_NEAR(r.t, (k + 0.5) * period, 1e-12);
      ++k;
      if (r.t < 3.0) return;  // the second half: converged in azimuth
      error_sum += angleDiff(std::atan2(r.estimate.mean.y(), r.estimate.mean.x()),
                             std::atan2(r.source_in_head.y(), r.source_in_head.x()));
      ++scored;
    });
  }
  ASSERT_GT(scored, 150);
  RecordProperty("mean_signed_azimuth_error_mdeg", static_cast<int>(std::lround(1000.0 * rad2deg(error_sum / scored))));
  EXPECT_LT(std::abs(error_sum / scored), 0.5 * lag);
}

TEST(Simulator, RunsAreReproducibleAndSeedsDiffer) {
  Scenario sc = shortScenario();
  sc.duration_s = 2.0;
  auto final_entropy = [&](uint64_t seed) { return Simulator(sc, "rotation", seed).run().final_entropy; };
  EXPECT_EQ(final_entropy(3), final_entropy(3));
  EXPECT_NE(final_entropy(3), final_entropy(4));
}

TEST(Simulator, DifferentialBaseAndIntermittentSource) {
  // The differential, intermittent example for 4 s: the base is never told to move sideways,
  // the head never enters the keep-out radius of the truth, and the silences (0.5 s of every
  // 2 s) are detected as inactive windows.
  Scenario sc = loadScenario(std::string(BINLOC_SCENARIO_DIR) + "/intermittent_differential.yaml");
  sc.duration_s = 4.0;
  Simulator sim(sc, "info_gradient", 5);
  int inactive = 0, steps = 0;
  sim.run([&](const StepRecord& r, const GmSrUkf&) {
    ++steps;
    EXPECT_EQ(r.command.base_vy, 0.0);
    EXPECT_GE(r.source_in_head.norm(), sc.controller.keep_out_radius - 0.05);
    if (!r.active) ++inactive;
  });
  EXPECT_GE(inactive, 0.2 * steps);  // 25% of the time is silence
  EXPECT_LE(inactive, 0.5 * steps);
}

TEST(Simulator, RejectsAnUnknownStrategy) {
  try {
    Simulator sim(shortScenario(), "wander", 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wander"), std::string::npos);
  }
}

TEST(Simulator, SummaryJsonIsOneLineThatReadsBackWithNullForNaN) {
  Summary s;
  s.strategy = "static";
  s.time_to_5deg_s = NAN;
  s.final_entropy = -4.25;
  const std::string j = summaryJson(s);
  EXPECT_EQ(j.find('\n'), std::string::npos);
  const nlohmann::json back = nlohmann::json::parse(j);
  EXPECT_TRUE(back.at("time_to_5deg_s").is_null());
  EXPECT_EQ(back.at("front_back_correct"), false);
  EXPECT_EQ(back.at("strategy"), "static");
  EXPECT_EQ(back.at("final_entropy"), -4.25);
}

// A scenario name is the user's text: quotes, a backslash and a control character stay a string.
TEST(Simulator, SummaryJsonEscapesTheScenarioName) {
  Summary s;
  s.scenario = "room \"B\" \\ north\tside";
  const nlohmann::json back = nlohmann::json::parse(summaryJson(s));
  EXPECT_EQ(back.at("scenario").get<std::string>(), s.scenario);
}
