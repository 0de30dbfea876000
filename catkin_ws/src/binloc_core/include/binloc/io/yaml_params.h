#pragma once
// Typed reading of parameter sections from YAML files (yaml-cpp) with errors that name the
// offending key, for every `--params FILE.yaml` in binloc. Usage:
//   YAML::Node n = loadYamlFile(path);            // throws "FILE: cannot parse: ..."
//   const YAML::Node s = n["likelihood"];
//   rejectUnknownKeys(s, "likelihood", {"window_s", "band_low_hz"});
//   readOptional(s, "window_s", params.window_s);  // keeps the default when absent
// and, for a settings struct with a parameter table (binloc/common/param_table.h),
//   readParams(n["filter"], FilterParams::table(), filter);  // every key, bound and relation
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "binloc/common/param_table.h"

namespace binloc {

/// Parses a YAML file; throws std::runtime_error "PATH: <reason>" when it is missing or malformed.
YAML::Node loadYamlFile(const std::string& path);

/// Throws std::runtime_error naming `section` and the first key of `node` not in `allowed`
/// (catches misspelt parameters, which would otherwise be silently ignored). A null node passes.
void rejectUnknownKeys(const YAML::Node& node, const std::string& section, std::initializer_list<const char*> allowed);

/// If `node` has `key`, converts it to T and stores it in `value`; leaves `value` alone when the
/// key is absent. Throws std::runtime_error naming the key and the expected type when the
/// value does not convert (e.g. a string where a number is expected).
template <class T>
void readOptional(const YAML::Node& node, const char* key, T& value) {
  if (!node || !node.IsMap()) return;
  const YAML::Node v = node[key];
  if (!v) return;
  try {
    value = v.as<T>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(std::string("parameter '") + key + "': cannot read '" +
                             (v.IsScalar() ? v.Scalar() : std::string("<non-scalar>")) + "' as the expected type");
  }
}

/// As readOptional, but a missing key is an error naming it.
template <class T>
void readRequired(const YAML::Node& node, const char* key, T& value) {
  if (!node || !node.IsMap() || !node[key])
    throw std::runtime_error(std::string("parameter '") + key + "' is required but missing");
  readOptional(node, key, value);
}

/// The value of dotted key `name` ("limits.max_linear_speed") below `section`; a null node
/// when absent.
YAML::Node findKey(const YAML::Node& section, const std::string& name);
/// As rejectUnknownKeys, with dotted names: a key is known when it is a name, or the prefix of
/// names (then its value must be a map, checked the same way).
void rejectUnknownKeys(const YAML::Node& section, const std::string& where, const std::vector<std::string>& names);
/// The value of a numeric-kind parameter (a choice as its index), refused with the key, the
/// expected kind, the bounds and the unit when it does not convert or fit.
double readNumber(const YAML::Node& value, const std::string& key, ParamKind kind, const Bounds& bounds,
                  const std::string& unit, const std::vector<std::string>& choices);
std::string readText(const YAML::Node& value, const std::string& key);

/// Reads every parameter of `table` present in `section` into `s` (absent ones keep their
/// values), then checks the whole struct. Throws std::runtime_error naming the key with its
/// section, the bounds and the unit: an unknown key, a value of the wrong type or out of
/// bounds, a relation between parameters that does not hold. A null section changes nothing.
template <class S>
void readParams(const YAML::Node& section, const ParamTable<S>& table, S& s) {
  if (section && !section.IsNull()) {
    rejectUnknownKeys(section, table.section(), table.names());
    for (const Param<S>& p : table.params()) {
      const YAML::Node v = findKey(section, p.name);
      if (!v) continue;
      const std::string key = table.qualified(p.name);
      if (p.kind == ParamKind::kText) {
        p.set_text(s, readText(v, key));
        continue;
      }
      const double x = readNumber(v, key, p.kind, p.bounds, p.unit, p.choices);
      const std::string bad = kindRefusal(key, x, p.kind, p.type_lowest, p.type_highest, p.choices);
      if (!bad.empty()) throw std::runtime_error("parameter " + bad);
      p.set(s, x);
    }
  }
  const std::string problem = table.validate(s);
  if (!problem.empty()) throw std::runtime_error(problem);
}

/// A settings struct S (S::table() names its keys) from its section; `defaults` for absent keys.
template <class S>
S paramsFromYaml(const YAML::Node& section, S defaults = {}) {
  readParams(section, S::table(), defaults);
  return defaults;
}

}  // namespace binloc
