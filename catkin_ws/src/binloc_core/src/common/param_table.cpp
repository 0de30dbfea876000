#include "binloc/common/param_table.h"

#include <cmath>
#include <sstream>

namespace binloc {

std::string formatNumber(double v) {
  std::ostringstream s;
  s.precision(12);  // integers (seeds, counts) in full; no binary-fraction tails
  s << v;
  return s.str();
}

namespace {
Bounds make(double lo, bool lo_open, double hi, bool hi_open) {
  Bounds b;
  b.lo = lo;
  b.hi = hi;
  b.lo_open = lo_open;
  b.hi_open = hi_open;
  return b;
}
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

bool Bounds::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above_lo = lo_open ? v > lo : v >= lo;
  const bool below_hi = hi_open ? v < hi : v <= hi;
  return above_lo && below_hi;
}

std::string Bounds::text(const std::string& unit) const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  std::string t;
  if (has_lo && has_hi) {
    t = std::string("in ") + (lo_open ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) + (hi_open ? ")" : "]");
  } else if (has_lo) {
    t = (lo_open ? "> " : ">= ") + formatNumber(lo);
  } else if (has_hi) {
    t = (hi_open ? "< " : "<= ") + formatNumber(hi);
  } else {
    t = "finite";
  }
  return unit.empty() ? t : t + " " + unit;
}

Bounds anyFinite() { return make(-kInf, false, kInf, false); }
Bounds atLeast(double lo) { return make(lo, false, kInf, false); }
Bounds above(double lo) { return make(lo, true, kInf, false); }
Bounds below(double hi) { return make(-kInf, false, hi, true); }
Bounds closed(double lo, double hi) { return make(lo, false, hi, false); }
Bounds openClosed(double lo, double hi) { return make(lo, true, hi, false); }
Bounds closedOpen(double lo, double hi) { return make(lo, false, hi, true); }
Bounds open(double lo, double hi) { return make(lo, true, hi, true); }

const char* paramKindName(ParamKind kind) {
  switch (kind) {
    case ParamKind::kReal:
      return "a number";
    case ParamKind::kInteger:
      return "an integer";
    case ParamKind::kBoolean:
      return "true or false";
    case ParamKind::kChoice:
      return "one of the names";
    case ParamKind::kText:
      return "a string";
  }
  return "?";
}

std::string boundsRefusal(const std::string& name, double value, const Bounds& bounds, const std::string& unit) {
  return name + " must be " + bounds.text(unit) + " (got " + formatNumber(value) + ")";
}

std::string kindRefusal(const std::string& name, double value, ParamKind kind, double lowest, double highest,
                        const std::vector<std::string>& choices) {
  switch (kind) {
    case ParamKind::kReal:
      return "";  // any double is stored; validate() judges it
    case ParamKind::kInteger:
      if (std::floor(value) == value && value >= lowest && value <= highest) return "";
      return name + " must be an integer in [" + formatNumber(lowest) + ", " + formatNumber(highest) + "] (got " +
             formatNumber(value) + ")";
    case ParamKind::kBoolean:
      if (value == 0.0 || value == 1.0) return "";
      return name + " must be 0 or 1 (got " + formatNumber(value) + ")";
    case ParamKind::kChoice:
      if (std::floor(value) == value && value >= 0.0 && value < static_cast<double>(choices.size())) return "";
      return name + " must name one of the choices (got index " + formatNumber(value) + ")";
    case ParamKind::kText:
      return name + " is a string: set it by name";
  }
  return "";
}

std::string joinProblems(const std::vector<std::string>& problems) {
  std::string out;
  for (std::size_t i = 0; i < problems.size(); ++i) out += (i ? "; " : "") + problems[i];
  return out;
}

}  // namespace binloc
