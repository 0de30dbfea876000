#include "binloc/likelihood/elevation_marginal.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "binloc/rt/angles.h"

namespace binloc {
namespace {

// Terms more than this many nats below a sum's largest change it by less than 1e-17.
constexpr double kNegligibleNats = 40.0;

}  // namespace

ElevationMarginal::ElevationMarginal(const HrtfSet& hrtf, double min_elevation, double max_elevation) {
  rings_.push_back(&hrtf);
  const double tolerance = deg2rad(kRingElevationToleranceDeg);
  for (const HrtfSet& ring : hrtf.elevated())
    if (ring.elevation() >= min_elevation - tolerance && ring.elevation() <= max_elevation + tolerance)
      rings_.push_back(&ring);
  for (size_t r = 0; r < rings_.size(); ++r) {
    offset_.push_back(ring_of_.size());
    ring_of_.insert(ring_of_.end(), rings_[r]->size(), r);
  }
  const std::vector<double>& grid = hrtf.azimuths();
  for (size_t r = 1; r < rings_.size(); ++r) {
    const HrtfSet& ring = *rings_[r];
    const long n = static_cast<long>(ring.size());
    for (const double az : grid) {
      // Grid azimuths ascend from -pi + step: position of az in steps from the ring's first.
      double u = wrapAngle(az - ring.azimuths().front()) / ring.gridStep();
      if (u < 0.0) u += static_cast<double>(n);
      const double i = std::floor(u), t = u - i;
      std::array<size_t, 4> taps{};
      for (long j = 0; j < 4; ++j)
        taps[static_cast<size_t>(j)] = offset_[r] + static_cast<size_t>(((static_cast<long>(i) - 1 + j) % n + n) % n);
      taps_.push_back(taps);
      const double t2 = t * t, t3 = t2 * t;
      tap_weights_.push_back({0.5 * (-t3 + 2.0 * t2 - t), 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0),
                              0.5 * (-3.0 * t3 + 4.0 * t2 + t), 0.5 * (t3 - t2)});
    }
  }
}

size_t ElevationMarginal::neighbour(size_t direction, long step) const {
  const size_t r = ring_of_[direction];
  const long n = static_cast<long>(rings_[r]->size());
  const long i = static_cast<long>(direction - offset_[r]) + step;
  return offset_[r] + static_cast<size_t>((i % n + n) % n);
}

double ElevationMarginal::azimuth(size_t direction) const {
  return rings_[ring_of_[direction]]->azimuths()[indexInRing(direction)];
}

double ElevationMarginal::elevation(size_t direction) const { return rings_[ring_of_[direction]]->elevation(); }

double ElevationMarginal::step(size_t direction) const { return rings_[ring_of_[direction]]->gridStep(); }

void ElevationMarginal::combine(const Eigen::VectorXd& residual, double noise,
                                std::vector<double>* log_likelihood) const {
  std::vector<double>& out = *log_likelihood;
  const size_t grid = rings_.front()->size();
  const double least = residual.minCoeff();
  double best = -std::numeric_limits<double>::infinity();
  for (size_t g = 0; g < grid; ++g) {
    // Terms -(res - least) / noise <= 0 (up to the cubic's overshoot), log-sum-exp'd.
    double top = -(residual[static_cast<Eigen::Index>(g)] - least) / noise;
    double sum = 1.0;  // the horizontal term, relative to top
    for (size_t r = 1; r < rings_.size(); ++r) {
      const size_t i = (r - 1) * grid + g;
      double value = 0.0;
      for (size_t j = 0; j < 4; ++j) value += tap_weights_[i][j] * residual[static_cast<Eigen::Index>(taps_[i][j])];
      const double term = -(value - least) / noise;
      if (term > top) {
        sum = (top - term > -kNegligibleNats ? sum * std::exp(top - term) : 0.0) + 1.0;
        top = term;
      } else if (term - top > -kNegligibleNats) {
        sum += std::exp(term - top);
      }
    }
    out[g] = top + std::log(sum);
    best = std::max(best, out[g]);
  }
  for (size_t g = 0; g < grid; ++g) out[g] -= best;
}

}  // namespace binloc
