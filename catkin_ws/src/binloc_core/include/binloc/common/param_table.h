#pragma once
// One table per settings struct: each parameter's name, member, bounds, unit and a line of doc.
// The YAML reading (binloc/io/yaml_params.h: readParams), the validation (validate()) and the
// names a client may set (the set_param list) are all generated from it, so that a parameter
// is named in one place. Nested structs are tables of their own, nested under a dotted prefix
// ("limits.max_linear_speed"). Relations between parameters (range_min < range_max) are
// checks of the table. Built once, on first use; never on a periodic path.
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace binloc {

/// The accepted values of a numeric parameter: finite, in [lo, hi], either end open or infinite.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  bool contains(double value) const;  ///< false for NaN and +-Inf
  /// "in (0, 10]", "> 0", ">= 0", "<= 5" or "finite", followed by " UNIT" when given.
  std::string text(const std::string& unit) const;
};
Bounds anyFinite();
Bounds atLeast(double lo);                ///< [lo, inf)
Bounds above(double lo);                  ///< (lo, inf)
Bounds below(double hi);                  ///< (-inf, hi)
Bounds closed(double lo, double hi);      ///< [lo, hi]
Bounds openClosed(double lo, double hi);  ///< (lo, hi]
Bounds closedOpen(double lo, double hi);  ///< [lo, hi)
Bounds open(double lo, double hi);        ///< (lo, hi)

enum class ParamKind : unsigned char { kReal, kInteger, kBoolean, kChoice, kText };
const char* paramKindName(ParamKind kind);  ///< "a number", "an integer", ... for messages

/// One parameter of struct S. Numeric kinds (real, integer, boolean as 0/1, choice as the
/// index in `choices`) go through get/set; text through get_text/set_text.
template <class S>
struct Param {
  std::string name;  ///< key; dotted below a nested table
  ParamKind kind = ParamKind::kReal;
  Bounds bounds;     ///< real and integer
  std::string unit;  ///< "" for none
  std::string doc;   ///< one line
  std::vector<std::string> choices;
  /// The range of the member's own type: what a value must fit before it is stored.
  double type_lowest = -std::numeric_limits<double>::infinity();
  double type_highest = std::numeric_limits<double>::infinity();
  std::function<double(const S&)> get;
  std::function<void(S&, double)> set;
  std::function<std::string(const S&)> get_text;
  std::function<void(S&, const std::string&)> set_text;
};

/// `value` as messages print it (12 significant digits: 0.1, 20130614, 1e-05).
std::string formatNumber(double value);
/// "NAME must be BOUNDS UNIT (got VALUE)": the refusal of a numeric value out of its bounds.
std::string boundsRefusal(const std::string& name, double value, const Bounds& bounds, const std::string& unit);
/// Checks that `value` fits `kind` (integral for integer, 0 or 1 for boolean, a valid index
/// for choice) and the range [lowest, highest] of the member's type; "" or why not.
std::string kindRefusal(const std::string& name, double value, ParamKind kind, double lowest, double highest,
                        const std::vector<std::string>& choices);
/// The problems joined with "; " ("" for none).
std::string joinProblems(const std::vector<std::string>& problems);

template <class S>
class ParamTable {
 public:
  /// `section`: the name of the struct's section in a parameter file ("filter"); it qualifies
  /// the names in messages ("filter.range_count"). "" for top-level names.
  explicit ParamTable(std::string section) : section_(std::move(section)) {}

  template <class T>
  ParamTable& real(const char* name, T S::*member, Bounds bounds, const char* unit, const char* doc) {
    return numeric(name, ParamKind::kReal, member, bounds, unit, doc);
  }
  template <class T>
  ParamTable& integer(const char* name, T S::*member, Bounds bounds, const char* unit, const char* doc) {
    return numeric(name, ParamKind::kInteger, member, bounds, unit, doc);
  }
  ParamTable& boolean(const char* name, bool S::*member, const char* doc) {
    return numeric(name, ParamKind::kBoolean, member, closed(0.0, 1.0), "", doc);
  }
  /// An enum (or any value type) chosen by name.
  template <class E>
  ParamTable& choice(const char* name, E S::*member, std::vector<std::pair<std::string, E>> options, const char* doc) {
    Param<S> p = describe(name, ParamKind::kChoice, anyFinite(), "", doc);
    for (const auto& o : options) p.choices.push_back(o.first);
    p.get = [member, options](const S& s) {
      for (std::size_t i = 0; i < options.size(); ++i)
        if (options[i].second == s.*member) return static_cast<double>(i);
      return -1.0;
    };
    p.set = [member, options](S& s, double index) { s.*member = options[static_cast<std::size_t>(index)].second; };
    params_.push_back(std::move(p));
    return *this;
  }
  ParamTable& text(const char* name, std::string S::*member, const char* doc) {
    Param<S> p = describe(name, ParamKind::kText, anyFinite(), "", doc);
    p.get_text = [member](const S& s) { return s.*member; };
    p.set_text = [member](S& s, const std::string& v) { s.*member = v; };
    params_.push_back(std::move(p));
    return *this;
  }
  /// Every parameter and check of `sub` under "NAME.", on member `member`.
  template <class T>
  ParamTable& nest(const char* name, T S::*member, const ParamTable<T>& sub) {
    const std::string prefix = std::string(name) + ".";
    for (const Param<T>& q : sub.params()) {
      Param<S> p;
      p.name = prefix + q.name;
      p.kind = q.kind;
      p.bounds = q.bounds;
      p.unit = q.unit;
      p.doc = q.doc;
      p.choices = q.choices;
      p.type_lowest = q.type_lowest;
      p.type_highest = q.type_highest;
      if (q.get) p.get = [member, f = q.get](const S& s) { return f(s.*member); };
      if (q.set) p.set = [member, f = q.set](S& s, double v) { f(s.*member, v); };
      if (q.get_text) p.get_text = [member, f = q.get_text](const S& s) { return f(s.*member); };
      if (q.set_text) p.set_text = [member, f = q.set_text](S& s, const std::string& v) { f(s.*member, v); };
      params_.push_back(std::move(p));
    }
    for (const auto& c : sub.checks()) {
      checks_.push_back([member, c, name = std::string(name)](const S& s) {
        const std::string bad = c(s.*member);
        return bad.empty() ? bad : name + ": " + bad;
      });
    }
    return *this;
  }
  /// A relation between parameters: "" when it holds, else a line naming them and the remedy.
  ParamTable& check(std::function<std::string(const S&)> relation) {
    checks_.push_back(std::move(relation));
    return *this;
  }

  const std::string& section() const { return section_; }
  const std::vector<Param<S>>& params() const { return params_; }
  const std::vector<std::function<std::string(const S&)>>& checks() const { return checks_; }
  /// "filter.range_count" (the name as messages give it).
  std::string qualified(const std::string& name) const { return section_.empty() ? name : section_ + "." + name; }
  const Param<S>* find(const std::string& name) const {
    for (const Param<S>& p : params_)
      if (p.name == name) return &p;
    return nullptr;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Param<S>& p : params_) out.push_back(p.name);
    return out;
  }

  /// Every bound and relation `s` breaks, one line each.
  std::vector<std::string> problems(const S& s) const {
    std::vector<std::string> out;
    for (const Param<S>& p : params_) {
      if (p.kind != ParamKind::kReal && p.kind != ParamKind::kInteger) continue;
      const double v = p.get(s);
      if (!p.bounds.contains(v)) out.push_back(boundsRefusal(qualified(p.name), v, p.bounds, p.unit));
    }
    for (const auto& c : checks_) {
      std::string bad = c(s);
      if (!bad.empty()) out.push_back(section_.empty() ? bad : section_ + ": " + bad);
    }
    return out;
  }
  /// "" when `s` is valid, else every problem on one line.
  std::string validate(const S& s) const { return joinProblems(problems(s)); }

  /// The reference of the table as Markdown rows: | key | default | accepted | doc |.
  std::string markdown(const S& defaults) const {
    std::string out;
    for (const Param<S>& p : params_) {
      out += "| `" + qualified(p.name) + "` | ";
      switch (p.kind) {
        case ParamKind::kText:
          out += p.get_text(defaults) + " | a name";
          break;
        case ParamKind::kBoolean:
          out += std::string(p.get(defaults) != 0.0 ? "true" : "false") + " | true or false";
          break;
        case ParamKind::kChoice: {
          out += p.choices.at(static_cast<std::size_t>(p.get(defaults))) + " | ";
          for (std::size_t i = 0; i < p.choices.size(); ++i) out += (i ? ", " : "") + p.choices[i];
          break;
        }
        default:
          out += formatNumber(p.get(defaults)) + (p.unit.empty() ? "" : " " + p.unit) + " | " + p.bounds.text(p.unit);
      }
      out += " | " + p.doc + " |\n";
    }
    return out;
  }

  /// Sets the numeric parameter `name` (kind checked; bounds are validate()'s); false and
  /// `error` for an unknown name, a text parameter or a value of the wrong kind.
  bool set(S& s, const std::string& name, double value, std::string* error) const {
    const Param<S>* p = find(name);
    if (!p || !p->set) {
      std::string known;
      for (const Param<S>& q : params_)
        if (q.set) known += (known.empty() ? "" : ", ") + q.name;
      *error = "unknown parameter '" + name + "' (known: " + known + ")";
      return false;
    }
    *error = kindRefusal(qualified(name), value, p->kind, p->type_lowest, p->type_highest, p->choices);
    if (!error->empty()) return false;
    p->set(s, value);
    return true;
  }

 private:
  Param<S> describe(const char* name, ParamKind kind, Bounds bounds, const char* unit, const char* doc) {
    Param<S> p;
    p.name = name;
    p.kind = kind;
    p.bounds = bounds;
    p.unit = unit;
    p.doc = doc;
    return p;
  }
  template <class T>
  ParamTable& numeric(const char* name, ParamKind kind, T S::*member, Bounds bounds, const char* unit,
                      const char* doc) {
    Param<S> p = describe(name, kind, bounds, unit, doc);
    p.get = [member](const S& s) { return static_cast<double>(s.*member); };
    p.set = [member](S& s, double v) { s.*member = static_cast<T>(v); };
    if (kind == ParamKind::kInteger) {
      p.type_lowest = static_cast<double>(std::numeric_limits<T>::lowest());
      p.type_highest = static_cast<double>(std::numeric_limits<T>::max());
    }
    params_.push_back(std::move(p));
    return *this;
  }

  std::string section_;
  std::vector<Param<S>> params_;
  std::vector<std::function<std::string(const S&)>> checks_;
};

}  // namespace binloc
