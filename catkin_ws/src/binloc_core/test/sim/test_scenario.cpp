// Scenario files: the shipped examples load; bad files give one-line errors naming the key.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "binloc/sim/scenario.h"

using namespace binloc;

namespace {

std::string scenario(const char* name) { return std::string(BINLOC_SCENARIO_DIR) + "/" + name; }

std::string errorOf(const std::string& text) {
  const std::string path = testing::TempDir() + "/binloc_scenario_test.yaml";
  std::ofstream(path) << text;
  try {
    loadScenario(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(Scenario, ShippedExamplesLoad) {
  const Scenario paper = loadScenario(scenario("paper.yaml"));
  EXPECT_EQ(paper.name, "paper");
  EXPECT_DOUBLE_EQ(paper.duration_s, 20.0);
  EXPECT_TRUE(paper.source.random);
  EXPECT_DOUBLE_EQ(paper.source.range_min, 1.0);
  EXPECT_DOUBLE_EQ(paper.snr_db, 20.0);
  EXPECT_EQ(paper.signal.kind, SignalKind::kBandNoise);
  EXPECT_DOUBLE_EQ(paper.likelihood.frame_s, 0.032);
  EXPECT_DOUBLE_EQ(paper.controller.limits.max_linear_speed, 0.3);
  const Scenario diff = loadScenario(scenario("intermittent_differential.yaml"));
  EXPECT_TRUE(diff.kinematics.differential);
  EXPECT_EQ(diff.controller.base, BaseKind::kDifferential);
  EXPECT_DOUBLE_EQ(diff.signal.intermittency_duty, 0.75);
  EXPECT_DOUBLE_EQ(diff.filter.odometry_translation_variance, 1e-3);  // its filter section
  const Scenario fixed = loadScenario(scenario("short_front_left.yaml"));
  std::mt19937_64 rng(1);
  EXPECT_NEAR((sourcePosition(fixed, rng) - Eigen::Vector2d(1.0, 1.732)).norm(), 0.0, 1e-12);
}

TEST(Scenario, RandomSourcesStayInTheirRange) {
  Scenario s;
  s.initial_base = Pose2{1.0, 2.0, 0.5};
  std::mt19937_64 rng(5);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector2d p = sourcePosition(s, rng) - Eigen::Vector2d(1.0, 2.0);
    EXPECT_GE(p.norm(), 1.0 - 1e-12);
    EXPECT_LE(p.norm(), 3.0 + 1e-12);
  }
}

TEST(Scenario, ErrorsNameTheProblem) {
  EXPECT_NE(errorOf("snr_db: 20\n").find("duration_s"), std::string::npos);
  EXPECT_NE(errorOf("duration_s: 5\nsoruce: {}\n").find("soruce"), std::string::npos);
  EXPECT_NE(errorOf("duration_s: 5\nsignal: {type: pink}\n").find("pink"), std::string::npos);
  EXPECT_NE(errorOf("duration_s: 5\nsource: {position: [1]}\n").find("source.position"), std::string::npos);
  EXPECT_NE(errorOf("duration_s: 5\nlimits: {max_linear_speed: -2}\n").find("max_linear_speed"), std::string::npos);
  EXPECT_NE(errorOf("duration_s: 5\ncontroller: {limits: {}}\n").find("top-level"), std::string::npos);
  EXPECT_NE(errorOf("duration_s: 5\nkinematics: {base: tank}\n").find("tank"), std::string::npos);
  EXPECT_NE(errorOf("duration_s: 5\nfilter: {range_count: many}\n").find("range_count"), std::string::npos);
  EXPECT_NE(errorOf("duration_s: [5\n").find("binloc_scenario_test.yaml"), std::string::npos);
  try {
    loadScenario("/nonexistent/x.yaml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.yaml"), std::string::npos);
  }
}
