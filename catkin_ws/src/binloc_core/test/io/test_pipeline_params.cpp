// binloc's parameter file: its three sections, and errors that name the file and the key.
#include <gtest/gtest.h>

#include <fstream>

#include "binloc/io/pipeline_params.h"

using namespace binloc;

TEST(PipelineParams, TheFileSetsItsThreeSectionsAndErrorsNameTheFileAndTheKey) {
  const std::string path = ::testing::TempDir() + "replay_params.yaml";
  std::ofstream(path)
      << "likelihood: {band_low_hz: 400}\nfilter: {max_hypotheses: 16, likelihood_mixture: {pinna_trust: 0.5}}\n"
         "controller: {rotation_rate: 0.3}\n";
  const PipelineParams p = pipelineParamsFromYaml(path);
  EXPECT_DOUBLE_EQ(p.likelihood.band_low_hz, 400.0);
  EXPECT_EQ(p.filter.max_hypotheses, 16);
  EXPECT_DOUBLE_EQ(p.filter.likelihood.pinna_trust, 0.5);
  EXPECT_DOUBLE_EQ(p.controller.rotation_rate, 0.3);  // the robot's section: read and checked, unused offline
  EXPECT_EQ(p.controller.strategy, ControllerParams().strategy);
  const std::pair<const char*, const char*> misspelt[] = {{"filtre: {max_hypotheses: 16}\n", "filtre"},
                                                          {"controller: {rotation_speed: 0.3}\n", "rotation_speed"}};
  for (const auto& [bad, key] : misspelt) {
    std::ofstream(path) << bad;
    try {
      pipelineParamsFromYaml(path);
      FAIL() << "an unknown key must be refused: " << bad;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + key + "'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

TEST(PipelineParams, AnOutOfBoundsValueIsRefusedWithTheFileKeyBoundAndUnit) {
  const std::string path = ::testing::TempDir() + "replay_params_bounds.yaml";
  std::ofstream(path) << "controller: {period: 2}\n";
  try {
    pipelineParamsFromYaml(path);
    FAIL() << "period 2 s must be refused";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": controller.period must be in (0, 1] s (got 2)");
  }
}
