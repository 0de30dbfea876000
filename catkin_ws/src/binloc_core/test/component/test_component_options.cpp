// ComponentOptions::validate(): the controller's period must be the control task's.
#include <gtest/gtest.h>

#include "binloc/component/component.h"

using namespace binloc::component;

TEST(ComponentOptions, TheDefaultTasksAcceptTheDefaultControllerPeriod) {
  const ComponentOptions o;
  EXPECT_DOUBLE_EQ(o.controlPeriod(), 0.1);  // 50 ms x 2
  EXPECT_EQ(o.validate(0.1), "");
  ComponentOptions fast;
  fast.filter_period_ns = 25000000;
  fast.control_multiple = 4;
  EXPECT_EQ(fast.validate(0.1), "");
}

TEST(ComponentOptions, AnotherControllerPeriodIsRefusedNamingTheParameterAndTheRemedy) {
  const std::string bad = ComponentOptions().validate(0.2);
  EXPECT_NE(bad.find("'controller.period' is 0.2 s"), std::string::npos) << bad;
  EXPECT_NE(bad.find("the control task's period, 0.1 s"), std::string::npos) << bad;
  EXPECT_NE(bad.find("set controller.period to 0.1"), std::string::npos) << bad;
}

TEST(ComponentOptions, InconsistentTaskOptionsAreRefused) {
  ComponentOptions o;
  o.control_multiple = 0;
  EXPECT_NE(o.validate(0.0).find("control_multiple (0) >= 1"), std::string::npos) << o.validate(0.0);
  ComponentOptions p;
  p.audio_slots = 0;
  EXPECT_NE(p.validate(0.1).find("audio_slots"), std::string::npos);
}
