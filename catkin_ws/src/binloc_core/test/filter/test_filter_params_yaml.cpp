#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include "binloc/filter/filter_params.h"
#include "binloc/io/yaml_params.h"

using namespace binloc;

TEST(FilterParamsYaml, ReadsKeysAndKeepsDefaults) {
  const YAML::Node n =
      YAML::Load("max_hypotheses: 32\nrange_max: 4.0\nlikelihood_mixture: {temperature: 3.0, max_components: 2}\n");
  const FilterParams p = paramsFromYaml<FilterParams>(n);
  EXPECT_EQ(p.max_hypotheses, 32);
  EXPECT_DOUBLE_EQ(p.range_max, 4.0);
  EXPECT_DOUBLE_EQ(p.likelihood.temperature, 3.0);
  EXPECT_EQ(p.likelihood.max_components, 2);
  EXPECT_DOUBLE_EQ(p.range_min, FilterParams{}.range_min);
  EXPECT_EQ(paramsFromYaml<FilterParams>(YAML::Node()).max_hypotheses, FilterParams{}.max_hypotheses);
}

TEST(FilterParamsYaml, NamesTheBadKey) {
  const auto message = [](const char* text) {
    try {
      paramsFromYaml<FilterParams>(YAML::Load(text));
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("max_hypothesis: 3").find("max_hypothesis"), std::string::npos);  // misspelt
  EXPECT_NE(message("range_count: many").find("range_count"), std::string::npos);
  EXPECT_NE(message("range_min: 9.0").find("range_min"), std::string::npos);  // > range_max
  EXPECT_NE(message("likelihood_mixture: {sigma: 1}").find("sigma"), std::string::npos);
}
