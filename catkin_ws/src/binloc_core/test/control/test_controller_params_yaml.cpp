// The `controller` section of a params or scenario file.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include "binloc/control/controller_params.h"
#include "binloc/io/yaml_params.h"

using namespace binloc;

TEST(ControllerParamsYaml, ReadsNestedSectionsAndKeepsDefaults) {
  const YAML::Node n = YAML::Load(
      "strategy: info_horizon\nbase: differential\nhorizon_steps: 8\n"
      "limits: {max_linear_speed: 0.2, neck_max: 1.5}\nitd: {head_radius: 0.09}\n");
  const ControllerParams p = paramsFromYaml<ControllerParams>(n);
  EXPECT_EQ(p.strategy, "info_horizon");
  EXPECT_EQ(p.base, BaseKind::Differential);
  EXPECT_EQ(p.horizon_steps, 8);
  EXPECT_DOUBLE_EQ(p.limits.max_linear_speed, 0.2);
  EXPECT_DOUBLE_EQ(p.limits.neck_max, 1.5);
  EXPECT_DOUBLE_EQ(p.itd.head_radius, 0.09);
  EXPECT_DOUBLE_EQ(p.period, ControllerParams{}.period);  // absent: default
  EXPECT_DOUBLE_EQ(p.itd.frequency_factor, ItdModelParams{}.frequency_factor);
}

TEST(ControllerParamsYaml, ErrorsNameTheKey) {
  auto message = [](const char* text) {
    try {
      paramsFromYaml<ControllerParams>(YAML::Load(text));
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("limits: {max_speed: 1}").find("max_speed"), std::string::npos);
  EXPECT_NE(message("strategy: wander").find("wander"), std::string::npos);
  EXPECT_NE(message("base: tracked").find("tracked"), std::string::npos);
  EXPECT_NE(message("rotation_rate: fast").find("rotation_rate"), std::string::npos);
  EXPECT_NE(message("keep_out_radius: -1").find("keep_out_radius"), std::string::npos);
  EXPECT_EQ(message("{}"), "no error");
}
