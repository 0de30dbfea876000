// The parameter tables of the stages' settings, through YAML: every key is read into a member
// of its own; values out of bounds or of the wrong type and unknown keys are refused with the
// key, the bounds and the unit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "binloc/control/controller_params.h"
#include "binloc/filter/filter_params.h"
#include "binloc/io/yaml_params.h"
#include "binloc/likelihood/params.h"

using namespace binloc;

namespace {

// A value of `p` that its bounds accept and that differs from the default `d`.
template <class S>
double otherValue(const Param<S>& p, const S& d) {
  const double v = p.get(d);
  const Bounds& b = p.bounds;
  switch (p.kind) {
    case ParamKind::kBoolean:
      return v == 0.0 ? 1.0 : 0.0;
    case ParamKind::kChoice:
      return v == 0.0 ? 1.0 : 0.0;
    case ParamKind::kInteger:
      if (b.contains(v + 1.0)) return v + 1.0;
      return v - 1.0;
    default:
      break;
  }
  if (std::isfinite(b.lo) && std::isfinite(b.hi)) {
    const double x = b.lo + 0.37 * (b.hi - b.lo);
    return x != v ? x : b.lo + 0.61 * (b.hi - b.lo);
  }
  if (v != 0.0 && b.contains(1.25 * v)) return 1.25 * v;
  return std::isfinite(b.lo) ? b.lo + 1.0 : std::isfinite(b.hi) ? b.hi - 1.0 : 0.5;
}

template <class S>
std::string yamlValue(const Param<S>& p, double x) {
  if (p.kind == ParamKind::kBoolean) return x != 0.0 ? "true" : "false";
  if (p.kind == ParamKind::kChoice) return p.choices.at(static_cast<std::size_t>(x));
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

// The YAML map that sets dotted key `name` to `value` (YAML text: a scalar or a flow map).
YAML::Node withKey(const std::string& name, const std::string& value) {
  std::string text, closing;
  std::size_t start = 0;
  for (std::size_t dot; (dot = name.find('.', start)) != std::string::npos; start = dot + 1) {
    text += name.substr(start, dot - start) + ": {";
    closing += "}";
  }
  return YAML::Load(text + name.substr(start) + ": " + value + closing);
}

template <class S>
std::string refusal(const YAML::Node& section) {
  S s;
  try {
    readParams(section, S::table(), s);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "accepted";
}

// Each key alone: it reaches a member that no other key reaches, and only that one.
template <class S>
void expectEveryKeyReadIntoItsOwnMember(const std::string& strategy_like) {
  const S defaults;
  ASSERT_EQ(S::table().validate(defaults), "");
  for (const Param<S>& p : S::table().params()) {
    const bool text = p.kind == ParamKind::kText;
    const double x = text ? 0.0 : otherValue(p, defaults);
    S s;
    ASSERT_NO_THROW(readParams(withKey(p.name, text ? strategy_like : yamlValue(p, x)), S::table(), s)) << p.name;
    for (const Param<S>& q : S::table().params()) {
      if (q.kind == ParamKind::kText) {
        EXPECT_EQ(q.get_text(s), &q == &p ? strategy_like : q.get_text(defaults)) << p.name << " -> " << q.name;
      } else {
        EXPECT_EQ(q.get(s), &q == &p ? x : q.get(defaults)) << p.name << " -> " << q.name;
      }
    }
  }
}

// Each bounded key just outside its bounds, and each key with a value of another type.
template <class S>
void expectBadValuesRefusedWithKeyBoundsAndUnit() {
  const ParamTable<S>& t = S::table();
  for (const Param<S>& p : t.params()) {
    const std::string key = t.qualified(p.name);
    const std::string wrong = p.kind == ParamKind::kText ? "{a: 1}" : "not_a_value";
    const std::string bad_type = refusal<S>(withKey(p.name, wrong));
    EXPECT_NE(bad_type.find("'" + key + "'"), std::string::npos) << bad_type;
    if (p.kind != ParamKind::kReal && p.kind != ParamKind::kInteger) continue;
    EXPECT_NE(bad_type.find(p.bounds.text(p.unit)), std::string::npos) << bad_type;
    if (!std::isfinite(p.bounds.lo)) continue;
    const double outside = p.bounds.lo_open ? p.bounds.lo : p.bounds.lo - 1.0;
    const std::string bad = refusal<S>(withKey(p.name, yamlValue(p, outside)));
    EXPECT_NE(bad.find(key + " must be " + p.bounds.text(p.unit)), std::string::npos) << bad;
  }
  EXPECT_NE(refusal<S>(withKey("no_such_key", "1")).find("unknown key 'no_such_key'"), std::string::npos);
}

}  // namespace

TEST(ParamTables, EveryLikelihoodKeyIsReadIntoItsOwnMember) {
  expectEveryKeyReadIntoItsOwnMember<LikelihoodParams>("");
}
TEST(ParamTables, EveryFilterKeyIsReadIntoItsOwnMember) { expectEveryKeyReadIntoItsOwnMember<FilterParams>(""); }
TEST(ParamTables, EveryControllerKeyIsReadIntoItsOwnMember) {
  expectEveryKeyReadIntoItsOwnMember<ControllerParams>("rotation");
}

TEST(ParamTables, TheTablesHoldTheKeysThatParameterFilesUse) {
  // The keys as the parameter files (docs, scenarios, bags' params) spell them: a key dropped
  // or renamed in a table would make a file that works refused.
  EXPECT_EQ(LikelihoodParams::table().names(), (std::vector<std::string>{"window_s",
                                                                         "frame_s",
                                                                         "hop_s",
                                                                         "interaural_alignment",
                                                                         "window",
                                                                         "band_low_hz",
                                                                         "band_high_hz",
                                                                         "max_clipped_fraction",
                                                                         "elevation_min_deg",
                                                                         "elevation_max_deg",
                                                                         "elevation_step_deg",
                                                                         "false_alarm_rate",
                                                                         "noise_adaptation",
                                                                         "initial_noise_variance",
                                                                         "noise_shape_adaptation",
                                                                         "noise_max_coherence",
                                                                         "noise_learning_s",
                                                                         "noise_relearn_ratio",
                                                                         "noise_change_threshold",
                                                                         "max_peaks",
                                                                         "calibration_windows",
                                                                         "calibration_seed"}));
  EXPECT_EQ(FilterParams::table().names(), (std::vector<std::string>{"odometry_translation_variance",
                                                                     "odometry_rotation_variance",
                                                                     "source_motion_density",
                                                                     "range_min",
                                                                     "range_max",
                                                                     "range_floor",
                                                                     "range_count",
                                                                     "initial_radial_sigma_per_spacing",
                                                                     "prune_weight",
                                                                     "max_hypotheses",
                                                                     "merge_distance",
                                                                     "outlier_gate_sigma",
                                                                     "reinit_after_outliers",
                                                                     "reinit_window",
                                                                     "reinit_tolerance",
                                                                     "innovation_memory",
                                                                     "max_inflation",
                                                                     "front_back_reopen_weight",
                                                                     "ukf_alpha",
                                                                     "ukf_beta",
                                                                     "ukf_kappa",
                                                                     "likelihood_mixture.max_components",
                                                                     "likelihood_mixture.temperature",
                                                                     "likelihood_mixture.min_sigma",
                                                                     "likelihood_mixture.max_sigma",
                                                                     "likelihood_mixture.min_relative_mass",
                                                                     "likelihood_mixture.pinna_trust",
                                                                     "likelihood_mixture.mirror_tolerance"}));
  EXPECT_EQ(ControllerParams::table().names(), (std::vector<std::string>{"strategy",
                                                                         "period",
                                                                         "base",
                                                                         "limits.max_linear_speed",
                                                                         "limits.max_linear_accel",
                                                                         "limits.max_yaw_rate",
                                                                         "limits.max_yaw_accel",
                                                                         "limits.max_base_yaw_rate",
                                                                         "limits.neck_centering_gain",
                                                                         "use_most_probable",
                                                                         "itd_noise_std",
                                                                         "ukf_alpha",
                                                                         "ukf_beta",
                                                                         "ukf_kappa",
                                                                         "keep_out_radius",
                                                                         "keep_out_min_weight",
                                                                         "rotation_rate",
                                                                         "circular_speed",
                                                                         "circular_facing_gain",
                                                                         "horizon_steps",
                                                                         "horizon_segments",
                                                                         "horizon_max_hypotheses",
                                                                         "horizon_refine_iterations",
                                                                         "measurements_per_step"}));
}

TEST(ParamTables, BadLikelihoodValuesAreRefusedWithKeyBoundsAndUnit) {
  expectBadValuesRefusedWithKeyBoundsAndUnit<LikelihoodParams>();
}
TEST(ParamTables, BadFilterValuesAreRefusedWithKeyBoundsAndUnit) {
  expectBadValuesRefusedWithKeyBoundsAndUnit<FilterParams>();
}
TEST(ParamTables, BadControllerValuesAreRefusedWithKeyBoundsAndUnit) {
  expectBadValuesRefusedWithKeyBoundsAndUnit<ControllerParams>();
}

TEST(ParamTables, RefusalsReadAsTheyShould) {
  EXPECT_EQ(refusal<ControllerParams>(YAML::Load("limits: {max_linear_speed: -1}")),
            "controller.limits.max_linear_speed must be > 0 m/s (got -1)");
  EXPECT_EQ(refusal<FilterParams>(YAML::Load("range_count: 1.5")),
            "parameter 'filter.range_count': cannot read '1.5' as an integer (expected >= 2)");
  EXPECT_EQ(refusal<FilterParams>(YAML::Load("range_min: 6")),
            "filter: need range_min < range_max: lower range_min below 5 m");
  EXPECT_EQ(refusal<LikelihoodParams>(YAML::Load("window: hamming")),
            "parameter 'likelihood.window': 'hamming' is not one of: hann, rectangular");
  EXPECT_EQ(refusal<ControllerParams>(YAML::Load("use_most_probable: maybe")),
            "parameter 'controller.use_most_probable': cannot read 'maybe' as true or false");
  EXPECT_EQ(refusal<ControllerParams>(YAML::Load("limits: {max_speed: 1}")),
            "parameter section 'controller.limits': unknown key 'max_speed' (known: max_linear_speed, "
            "max_linear_accel, max_yaw_rate, max_yaw_accel, max_base_yaw_rate, neck_centering_gain)");
  EXPECT_EQ(refusal<ControllerParams>(YAML::Load("limits: 3")), "parameter section 'controller.limits' must be a map");
}

TEST(ParamTables, TheParameterFileReferenceIsTheTables) {
  const std::string header = "| key | default | accepted | meaning |\n|---|---|---|---|\n";
  const std::string text =
      "# binloc's parameter file\n\n"
      "The sections of `binloc_replay --params FILE.yaml` and of the component's `~params`, generated from the\n"
      "parameter tables (`table()` of LikelihoodParams, FilterParams and ControllerParams): rerun\n"
      "`BINLOC_UPDATE_PARAMS_DOC=1 test_io --gtest_filter=ParamTables.TheParameterFileReferenceIsTheTables`\n"
      "after changing a table. A dotted key sits in a nested map (`limits: {max_linear_speed: 0.2}`).\n"
      "`controller.joints` is a list of {name, axis, min, max, max_speed} (the head's joints, joints.h).\n\n"
      "## likelihood\n\n" +
      header + LikelihoodParams::table().markdown(LikelihoodParams()) + "\n## filter\n\n" + header +
      FilterParams::table().markdown(FilterParams()) + "\n## controller\n\n" + header +
      ControllerParams::table().markdown(ControllerParams());
  if (std::getenv("BINLOC_UPDATE_PARAMS_DOC")) std::ofstream(BINLOC_PARAMS_DOC) << text;
  std::ifstream in(BINLOC_PARAMS_DOC);
  std::stringstream doc;
  doc << in.rdbuf();
  EXPECT_EQ(doc.str(), text) << BINLOC_PARAMS_DOC << " is stale: regenerate it as it says";
  EXPECT_NE(text.find("| `controller.limits.max_linear_speed` | 0.3 m/s | > 0 m/s | norm of the head's "
                      "translational velocity |"),
            std::string::npos);
  EXPECT_NE(text.find("| `likelihood.window` | hann | hann, rectangular | STFT window |"), std::string::npos);
}
