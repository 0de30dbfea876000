// The `controller` section of a params or scenario file.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include "binloc/control/controller_params_yaml.h"

using namespace binloc;

TEST(ControllerParamsYaml, ReadsNestedSectionsAndKeepsDefaults) {
  const YAML::Node n = YAML::Load(
      "strategy: info_horizon\nbase: differential\nhorizon_steps: 8\n"
      "limits: {max_linear_speed: 0.2}\n"
      "joints: [{name: tilt, axis: pitch, min: -0.3, max: 0.6}, {name: pan, max_speed: 2.0}]\n");
  const ControllerParams p = controllerParamsFromYaml(n);
  EXPECT_EQ(p.strategy, "info_horizon");
  EXPECT_EQ(p.base, BaseKind::kDifferential);
  EXPECT_EQ(p.horizon_steps, 8);
  EXPECT_DOUBLE_EQ(p.limits.max_linear_speed, 0.2);
  EXPECT_DOUBLE_EQ(p.period, ControllerParams{}.period);  // absent: default
  // The joints list replaces the default head; absent keys take JointSpec's defaults.
  ASSERT_EQ(p.joints.size(), 2u);
  EXPECT_EQ(p.joints[0].name, "tilt");
  EXPECT_EQ(p.joints[0].axis, JointAxis::kPitch);
  EXPECT_DOUBLE_EQ(p.joints[0].min, -0.3);
  EXPECT_DOUBLE_EQ(p.joints[0].max, 0.6);
  EXPECT_DOUBLE_EQ(p.joints[0].max_speed, JointSpec{}.max_speed);
  EXPECT_EQ(p.joints[1].name, "pan");
  EXPECT_EQ(p.joints[1].axis, JointAxis::kYaw);
  EXPECT_DOUBLE_EQ(p.joints[1].min, JointSpec{}.min);
  EXPECT_DOUBLE_EQ(p.joints[1].max_speed, 2.0);
  EXPECT_EQ(controllerParamsFromYaml(YAML::Load("{}")).joints[0].name, "neck_joint");
}

TEST(ControllerParamsYaml, ErrorsNameTheKey) {
  auto message = [](const char* text) {
    try {
      controllerParamsFromYaml(YAML::Load(text));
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
  EXPECT_NE(message("joints: [{name: pan, axis: z}]").find("controller.joints[0].axis"), std::string::npos);
  EXPECT_NE(message("joints: [{name: pan, limit: 1}]").find("limit"), std::string::npos);
  EXPECT_NE(message("joints: [{name: tilt, axis: pitch}]").find("0 yaw joints"), std::string::npos);
  EXPECT_NE(message("itd: {head_radius: 0.09}").find("fitted to the HRTF file"), std::string::npos);
  EXPECT_EQ(message("{}"), "no error");
}
