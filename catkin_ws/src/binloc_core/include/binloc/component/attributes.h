#pragma once
// The attributes of the component (GenoM attributes: values a client sets through a service,
// each checked by a validate step before it reaches the periodic path). A plain value, so that
// a whole validated set is handed to the task thread at once.
#include <string>
#include <vector>

#include "binloc/common/param_table.h"
#include "binloc/component/ports.h"

namespace binloc {
namespace component {

struct Attributes {
  char strategy[kNameSize] = "info_gradient";  // motion strategy of the control task
  double no_audio_timeout = 0.5;               // s without audio before e_no_audio
  double tf_tolerance = 0.25;                  // s a head pose may be held beyond the newest tf sample
  bool phase_lock = true;                      // align the filter releases to the audio chunk arrivals
  double phase_margin = 0.002;                 // s between a chunk's arrival and the filter release
  double late_chunk_grace = 0.004;             // s the phase-locked filter waits at most for an overdue chunk
  double outage_grace = 2.0;                   // s a Localize goal stays paused on an outage before it ends

  /// The numeric attributes: the SetParam service's names and the nodelet's parameters of the
  /// same names (strategy has its own service).
  static const ParamTable<Attributes>& table();
};

/// One line naming the bad value and the accepted range, or "" when `a` is valid;
/// `strategies` is the list the controller knows.
std::string validate(const Attributes& a, const std::vector<std::string>& strategies);

/// Sets attribute `name` of `a` to `value`; false (and `error` says why) for an unknown name.
/// The caller still runs validate() on the result.
bool setNumericAttribute(Attributes& a, const std::string& name, double value, std::string* error);
/// Sets the strategy name; false when it does not fit.
bool setStrategyName(Attributes& a, const std::string& name, std::string* error);

}  // namespace component
}  // namespace binloc
