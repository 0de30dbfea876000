#include "binloc/component/attributes.h"

#include <cstdio>

namespace binloc {
namespace component {

namespace {
std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}
}  // namespace

const ParamTable<Attributes>& Attributes::table() {
  using A = Attributes;
  static const ParamTable<A> t =
      ParamTable<A>("")
          .real("no_audio_timeout", &A::no_audio_timeout, openClosed(0.0, 10.0), "s",
                "time without audio before e_no_audio")
          .real("tf_tolerance", &A::tf_tolerance, closed(0.0, 5.0), "s",
                "time a head pose may be held beyond the newest tf sample")
          .boolean("phase_lock", &A::phase_lock, "align the filter releases to the audio chunk arrivals")
          .real("phase_margin", &A::phase_margin, closed(0.0, 0.02), "s",
                "time between a chunk's arrival and the filter release")
          .real("late_chunk_grace", &A::late_chunk_grace, closed(0.0, 0.02), "s",
                "longest wait of the phase-locked filter for an overdue chunk")
          .real("outage_grace", &A::outage_grace, closed(0.0, 60.0), "s",
                "longest pause of a Localize goal on an audio, tf or neck outage before it ends with the "
                "outage's exception (0: it ends at once)");
  return t;
}

std::string validate(const Attributes& a, const std::vector<std::string>& strategies) {
  std::vector<std::string> bad;
  bool known = false;
  for (const std::string& s : strategies) known = known || s == a.strategy;
  if (!known)
    bad.push_back(std::string("strategy '") + a.strategy + "' is unknown (known: " + joined(strategies) + ")");
  for (std::string& p : Attributes::table().problems(a)) bad.push_back(std::move(p));
  return bad.empty() ? "" : "e_bad_param: " + joinProblems(bad);
}

bool setNumericAttribute(Attributes& a, const std::string& name, double value, std::string* error) {
  if (!Attributes::table().find(name)) {
    *error = "e_bad_param: unknown attribute '" + name + "' (known: " + joined(Attributes::table().names()) + ")";
    return false;
  }
  if (Attributes::table().set(a, name, value, error)) return true;
  *error = "e_bad_param: " + *error;
  return false;
}

bool setStrategyName(Attributes& a, const std::string& name, std::string* error) {
  if (name.empty() || name.size() >= kNameSize) {
    *error = "e_bad_param: strategy name must have 1 to " + std::to_string(kNameSize - 1) + " characters";
    return false;
  }
  std::snprintf(a.strategy, kNameSize, "%s", name.c_str());
  return true;
}

}  // namespace component
}  // namespace binloc
