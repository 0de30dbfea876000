#pragma once
// Stage 1's directions over several elevations, and the azimuth likelihood marginalised over
// elevation.
//
// The interaural cues of a source above or below the ears are those of a horizontal source
// nearer the median plane (the lateral angle asin(cos(e) sin(theta)) is what the ITD measures):
// a horizontal-only model places a talker 30 deg above the ears 5 to 30 deg off in azimuth, and
// the head's rotation makes that error vary, which the filter cannot follow. Each ring of the
// HRTF set (HrtfSet::elevated) adds its directions to the likelihood's; the residual of every
// direction is computed as for the horizontal ring, and the log-likelihood on the horizontal
// grid is the log of the sum over rings of their likelihoods (a uniform prior over the rings,
// i.e. over elevation within the range; each elevated ring's residual interpolated to the
// grid's azimuths by a cubic, Catmull-Rom, through its four nearest directions):
//   L(theta) = log sum_e exp(-res_e(theta) / s2)   (shifted so that its max is 0).
// Where the elevations differ in fit by many nats (a window at 20 dB SNR), this is the best
// ring's likelihood; where they do not, the likelihood spreads over the azimuths the cone of
// confusion allows, which the filter's motion then resolves.
//
// Directions are numbered ring by ring: the horizontal grid first (as the HRTF set's grid),
// then each elevated ring's grid.
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "binloc/hrtf/hrtf_set.h"

namespace binloc {

class ElevationMarginal {
 public:
  /// The horizontal ring `hrtf` and its elevated rings within [min_elevation, max_elevation]
  /// (rad). Keeps a reference to `hrtf`.
  ElevationMarginal(const HrtfSet& hrtf, double min_elevation, double max_elevation);

  size_t directions() const { return ring_of_.size(); }
  size_t rings() const { return rings_.size(); }
  const HrtfSet& ring(size_t r) const { return *rings_[r]; }
  size_t ringOf(size_t direction) const { return ring_of_[direction]; }
  /// Index of `direction` within its ring.
  size_t indexInRing(size_t direction) const { return direction - offset_[ring_of_[direction]]; }
  /// The direction `step` grid points from `direction` along its ring (wrapped).
  size_t neighbour(size_t direction, long step) const;
  double azimuth(size_t direction) const;    ///< rad
  double elevation(size_t direction) const;  ///< rad
  double step(size_t direction) const;       ///< azimuth step of its ring, rad

  /// log_likelihood[g] = L(theta_g) on the horizontal grid from every direction's residual,
  /// in units of `noise` (the noise variance per bin), shifted so that its max is 0. With the
  /// horizontal ring alone it is -(residual - min) / noise. No allocation.
  void combine(const Eigen::VectorXd& residual, double noise, std::vector<double>* log_likelihood) const;

 private:
  std::vector<const HrtfSet*> rings_;
  std::vector<size_t> offset_;   ///< first direction of each ring
  std::vector<size_t> ring_of_;  ///< per direction
  /// Per elevated ring (from 1) and horizontal grid point: the four directions and cubic
  /// weights of the interpolated residual, rings()-1 blocks of grid size.
  std::vector<std::array<size_t, 4>> taps_;
  std::vector<std::array<double, 4>> tap_weights_;
};

}  // namespace binloc
