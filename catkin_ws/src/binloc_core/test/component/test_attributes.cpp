// The validate step of the attributes.
#include <gtest/gtest.h>

#include "binloc/component/attributes.h"

using namespace binloc::component;

namespace {
const std::vector<std::string> kStrategies = {"static", "rotation", "info_gradient"};
}

TEST(Attributes, DefaultsAreValid) { EXPECT_EQ(validate(Attributes(), kStrategies), ""); }

TEST(Attributes, BadValuesAreRefusedWithTheirNameAndRange) {
  Attributes a;
  std::string error;
  ASSERT_TRUE(setNumericAttribute(a, "no_audio_timeout", -1.0, &error));
  const std::string bad = validate(a, kStrategies);
  EXPECT_EQ(bad.rfind("e_bad_param: ", 0), 0u) << bad;
  EXPECT_NE(bad.find("no_audio_timeout must be in (0, 10] s (got -1"), std::string::npos) << bad;

  Attributes b;
  ASSERT_TRUE(setStrategyName(b, "spiral", &error));
  EXPECT_NE(validate(b, kStrategies).find("strategy 'spiral' is unknown (known: static, rotation, info_gradient)"),
            std::string::npos);

  Attributes c;
  ASSERT_TRUE(setNumericAttribute(c, "tf_tolerance", std::nan(""), &error));
  EXPECT_NE(validate(c, kStrategies).find("tf_tolerance"), std::string::npos);
}

TEST(Attributes, UnknownNamesAndNonBooleanFlagsAreRefused) {
  Attributes a;
  std::string error;
  EXPECT_FALSE(setNumericAttribute(a, "gain", 1.0, &error));
  EXPECT_NE(error.find("unknown attribute 'gain'"), std::string::npos);
  EXPECT_FALSE(setNumericAttribute(a, "phase_lock", 0.5, &error));
  EXPECT_NE(error.find("phase_lock must be 0 or 1"), std::string::npos);
  EXPECT_FALSE(setStrategyName(a, std::string(40, 'x'), &error));
  ASSERT_TRUE(setNumericAttribute(a, "phase_lock", 0.0, &error));
  EXPECT_FALSE(a.phase_lock);
}

TEST(Attributes, TheSetParamNamesAreTheTableAndEachSetsItsOwnAttribute) {
  // The names SetParam.srv and the nodelet's parameters document, with the member each sets.
  const std::vector<std::pair<std::string, double Attributes::*>> reals = {
      {"no_audio_timeout", &Attributes::no_audio_timeout},
      {"tf_tolerance", &Attributes::tf_tolerance},
      {"phase_margin", &Attributes::phase_margin},
      {"late_chunk_grace", &Attributes::late_chunk_grace},
      {"outage_grace", &Attributes::outage_grace}};
  EXPECT_EQ(Attributes::table().names(),
            (std::vector<std::string>{"no_audio_timeout", "tf_tolerance", "phase_lock", "phase_margin",
                                      "late_chunk_grace", "outage_grace"}));
  for (const auto& [name, member] : reals) {
    Attributes a;
    std::string error;
    ASSERT_TRUE(setNumericAttribute(a, name, 0.0125, &error)) << error;
    EXPECT_EQ(a.*member, 0.0125) << name;
    for (const auto& [other, other_member] : reals) {
      if (other == name) continue;
      EXPECT_EQ(a.*other_member, Attributes().*other_member) << name << " changed " << other;
    }
    EXPECT_EQ(a.phase_lock, Attributes().phase_lock) << name;
    EXPECT_EQ(validate(a, kStrategies), "") << name;
  }
}
