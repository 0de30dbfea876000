#include "binloc/filter/filter_params_yaml.h"

#include <stdexcept>

#include "binloc/io/yaml_params.h"

namespace binloc {

namespace {

void readSection(const YAML::Node& section, FilterParams& p) {
  rejectUnknownKeys(section, "filter",
                    {"odometry_translation_variance", "odometry_rotation_variance", "source_motion_density",
                     "range_min", "range_max", "range_count", "initial_radial_sigma_per_spacing", "prune_weight",
                     "max_hypotheses", "merge_distance", "outlier_gate_sigma", "reinit_after_outliers", "ukf_alpha", "ukf_beta",
                     "ukf_kappa", "likelihood_mixture"});
  readOptional(section, "odometry_translation_variance", p.odometry_translation_variance);
  readOptional(section, "odometry_rotation_variance", p.odometry_rotation_variance);
  readOptional(section, "source_motion_density", p.source_motion_density);
  readOptional(section, "range_min", p.range_min);
  readOptional(section, "range_max", p.range_max);
  readOptional(section, "range_count", p.range_count);
  readOptional(section, "initial_radial_sigma_per_spacing", p.initial_radial_sigma_per_spacing);
  readOptional(section, "prune_weight", p.prune_weight);
  readOptional(section, "max_hypotheses", p.max_hypotheses);
  readOptional(section, "merge_distance", p.merge_distance);
  readOptional(section, "outlier_gate_sigma", p.outlier_gate_sigma);
  readOptional(section, "reinit_after_outliers", p.reinit_after_outliers);
  readOptional(section, "ukf_alpha", p.ukf_alpha);
  readOptional(section, "ukf_beta", p.ukf_beta);
  readOptional(section, "ukf_kappa", p.ukf_kappa);
  if (section && section.IsMap() && section["likelihood_mixture"]) {
    const YAML::Node m = section["likelihood_mixture"];
    rejectUnknownKeys(m, "filter.likelihood_mixture",
                      {"max_components", "temperature", "min_sigma", "max_sigma", "min_relative_mass", "pinna_trust",
                       "mirror_tolerance"});
    readOptional(m, "max_components", p.likelihood.max_components);
    readOptional(m, "temperature", p.likelihood.temperature);
    readOptional(m, "min_sigma", p.likelihood.min_sigma);
    readOptional(m, "max_sigma", p.likelihood.max_sigma);
    readOptional(m, "min_relative_mass", p.likelihood.min_relative_mass);
    readOptional(m, "pinna_trust", p.likelihood.pinna_trust);
    readOptional(m, "mirror_tolerance", p.likelihood.mirror_tolerance);
  }
}

}  // namespace

FilterParams filterParamsFromYaml(const YAML::Node& section, FilterParams p) {
  if (section && !section.IsNull()) {
    readSection(section, p);
  }
  const std::string problem = p.validate();
  if (!problem.empty()) throw std::runtime_error("filter parameters: " + problem);
  return p;
}

}  // namespace binloc
