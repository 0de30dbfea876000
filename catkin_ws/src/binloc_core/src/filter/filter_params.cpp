#include "binloc/filter/filter_params.h"

#include <sstream>

namespace binloc {

std::string FilterParams::validate() const {
  std::ostringstream e;
  if (!(odometry_translation_variance >= 0.0)) e << "odometry_translation_variance must be >= 0; ";
  if (!(odometry_rotation_variance >= 0.0)) e << "odometry_rotation_variance must be >= 0; ";
  if (!(source_motion_density >= 0.0)) e << "source_motion_density must be >= 0; ";
  if (!(range_min > 0.0 && range_max > range_min)) e << "ranges need 0 < range_min < range_max; ";
  if (range_count < 2) e << "range_count must be >= 2; ";
  if (!(initial_radial_sigma_per_spacing > 0.0)) e << "initial_radial_sigma_per_spacing must be > 0; ";
  if (!(prune_weight >= 0.0 && prune_weight < 1.0)) e << "prune_weight must be in [0, 1); ";
  if (max_hypotheses < 1) e << "max_hypotheses must be >= 1; ";
  if (!(merge_distance >= 0.0)) e << "merge_distance must be >= 0; ";
  if (!(outlier_gate_sigma > 0.0)) e << "outlier_gate_sigma must be > 0; ";
  if (reinit_after_outliers < 1) e << "reinit_after_outliers must be >= 1; ";
  if (!(ukf_alpha > 0.0)) e << "ukf_alpha must be > 0; ";
  if (!(ukf_alpha * ukf_alpha * (2.0 + ukf_kappa) > 0.0)) e << "ukf_kappa must be > -2 (n + lambda > 0); ";
  const std::string l = likelihood.validate();
  if (!l.empty()) e << l << "; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);  // drop the trailing "; "
  return s;
}

}  // namespace binloc
