#include "binloc/io/yaml_params.h"

#include <algorithm>
#include <cstring>
#include <fstream>

namespace binloc {

YAML::Node loadYamlFile(const std::string& path) {
  if (!std::ifstream(path)) throw std::runtime_error(path + ": cannot open parameter file");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": malformed YAML: " + e.what());
  }
}

void rejectUnknownKeys(const YAML::Node& node, const std::string& section, std::initializer_list<const char*> allowed) {
  rejectUnknownKeys(node, section, std::vector<std::string>(allowed.begin(), allowed.end()));
}

YAML::Node findKey(const YAML::Node& section, const std::string& name) {
  if (!section.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const std::size_t dot = name.find('.');
  const YAML::Node next = section[name.substr(0, dot)];  // const: looks up without inserting
  if (!next || dot == std::string::npos) return next;
  return findKey(next, name.substr(dot + 1));
}

void rejectUnknownKeys(const YAML::Node& section, const std::string& where, const std::vector<std::string>& names) {
  if (!section || section.IsNull()) return;
  if (!section.IsMap()) throw std::runtime_error("parameter section '" + where + "' must be a map");
  for (const auto& entry : section) {
    const std::string key = entry.first.as<std::string>();
    std::vector<std::string> below;  // the names under "key." when key is a nested table
    bool leaf = false;
    for (const std::string& n : names) {
      if (n == key) leaf = true;
      if (n.size() > key.size() && n.compare(0, key.size() + 1, key + ".") == 0)
        below.push_back(n.substr(key.size() + 1));
    }
    if (leaf) continue;
    if (below.empty()) {
      std::vector<std::string> known;  // the keys of this level, each once
      for (const std::string& n : names) {
        const std::string k = n.substr(0, n.find('.'));
        if (std::find(known.begin(), known.end(), k) == known.end()) known.push_back(k);
      }
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw std::runtime_error("parameter section '" + where + "': unknown key '" + key + "' (known: " + list + ")");
    }
    rejectUnknownKeys(entry.second, where.empty() ? key : where + "." + key, below);
  }
}

double readNumber(const YAML::Node& value, const std::string& key, ParamKind kind, const Bounds& bounds,
                  const std::string& unit, const std::vector<std::string>& choices) {
  const std::string shown = value.IsScalar() ? value.Scalar() : std::string("<non-scalar>");
  try {
    switch (kind) {
      case ParamKind::kReal:
        return value.as<double>();
      case ParamKind::kInteger:
        return static_cast<double>(value.as<long long>());
      case ParamKind::kBoolean:
        return value.as<bool>() ? 1.0 : 0.0;
      case ParamKind::kChoice: {
        const std::string name = value.as<std::string>();
        for (std::size_t i = 0; i < choices.size(); ++i)
          if (choices[i] == name) return static_cast<double>(i);
        std::string list;
        for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
        throw std::runtime_error("parameter '" + key + "': '" + name + "' is not one of: " + list);
      }
      case ParamKind::kText:
        break;
    }
  } catch (const YAML::Exception&) {
  }
  const bool ranged = kind == ParamKind::kReal || kind == ParamKind::kInteger;
  throw std::runtime_error("parameter '" + key + "': cannot read '" + shown + "' as " + paramKindName(kind) +
                           (ranged ? " (expected " + bounds.text(unit) + ")" : std::string()));
}

std::string readText(const YAML::Node& value, const std::string& key) {
  if (!value.IsScalar()) throw std::runtime_error("parameter '" + key + "': expected a string, got a map or a list");
  return value.Scalar();
}

}  // namespace binloc
