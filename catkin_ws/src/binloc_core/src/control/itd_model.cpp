#include "binloc/control/itd_model.h"

#include <stdexcept>

namespace binloc {

const ParamTable<ItdModelParams>& ItdModelParams::table() {
  using P = ItdModelParams;
  static const ParamTable<P> t =
      ParamTable<P>("itd")
          .real("head_radius", &P::head_radius, open(0.02, 0.3), "m", "effective radius of the Woodworth sphere")
          .real("speed_of_sound", &P::speed_of_sound, open(100.0, 2000.0), "m/s", "speed of sound")
          .real("frequency_factor", &P::frequency_factor, closed(1.0, 1.5), "",
                "band ITD over high-frequency ITD: 1 (Woodworth) to 1.5 (Kuhn's low-frequency limit)")
          .real("two_path_length", &P::two_path_length, closedOpen(0.0, 1.0), "m",
                "decay length of the longer path's weight; 0 keeps only the shorter path");
  return t;
}

std::string ItdModelParams::validate() const { return table().validate(*this); }

ItdModel::ItdModel(const ItdModelParams& params) : params_(params) {
  const std::string err = params.validate();
  if (!err.empty()) throw std::invalid_argument(err);
}

}  // namespace binloc
