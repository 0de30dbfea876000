#pragma once
// Head-related impulse responses of a ring of constant elevation (the horizontal plane unless
// said otherwise), on a fine azimuth grid, from an AES69 SOFA file (libmysofa; sofa_rings.h),
// optionally with rings at other elevations for stage 1's elevation marginal.
//
// Conventions (checked against the data at load): azimuths in radians, REP-103 head frame,
// theta = atan2(y, x): 0 ahead, +pi/2 left, range (-pi, pi]. SOFA's spherical azimuth is
// counter-clockwise from the front seen from above, i.e. the same angle; receiver 0 is the left
// ear (+y). The load asserts that for the measured source nearest +90 deg the left ear's
// broadband delay is the smaller one (the left ear hears a left source first).
#include <array>
#include <complex>
#include <string>
#include <vector>

#include "binloc/hrtf/sofa_rings.h"

namespace binloc {

/// The MIT KEMAR (normal pinna) HRTF shipped by Debian's libmysofa1; the seed paper's head.
constexpr const char* kDefaultSofaPath = "/usr/share/libmysofa/MIT_KEMAR_normal_pinna.sofa";

/// A left/right pair of head-related impulse responses at one direction.
struct HrirPair {
  std::vector<float> left, right;
  double delay_left = 0.0, delay_right = 0.0;  ///< broadband delays, samples (fractional)
};

/// Left/right transfer functions of one direction on a set of DFT bins.
struct HrtfBins {
  std::vector<std::complex<double>> left, right;
};

class HrtfSet {
 public:
  /// Loads the elevation-0 ring of `path` (measured, or blended from the rings around it) and interpolates it to a
  /// uniform azimuth grid with `grid_step_deg` spacing (must divide 360): between two measurements, linearly in
  /// azimuth, each ear's broadband delay (broadband_delay.h) and its delay-aligned remainder separately, so the
  /// interaural delay is not smeared; for the few neighbour pairs whose delays do not align them (shadowed ear, 75-125
  /// deg) the responses themselves are blended instead. `sample_rate` > 0 resamples the HRIRs (libmysofa) to that rate
  /// first; 0 keeps the file's rate. Throws std::runtime_error naming the file and the problem: missing, unreadable,
  /// wrong convention (not SimpleFreeFieldHRIR, not 2 receivers), no horizontal ring, or ears in an unexpected order.
  /// `elevations_deg`: rings at these elevations (not 0) are loaded too, on a grid of
  /// elevatedGridStepDeg(grid_step_deg), as elevated(); those the file neither holds nor brackets
  /// (sofa_rings.h) are left out.
  static HrtfSet load(const std::string& path = kDefaultSofaPath, double grid_step_deg = 1.0, double sample_rate = 0.0,
                      const std::vector<double>& elevations_deg = {});
  /// The same from a ring already read; `origin` names it in error messages.
  static HrtfSet fromRing(const HrirRing& ring, double grid_step_deg, const std::string& origin);

  double sampleRate() const { return sample_rate_; }
  double elevation() const { return elevation_; }  ///< rad, of this ring
  /// Rings at other elevations (load's elevations_deg), ascending in elevation; none unless asked.
  const std::vector<HrtfSet>& elevated() const { return elevated_; }
  /// Azimuth step of the elevated rings, deg: at least 5 (they serve a marginal over elevation,
  /// interpolated in azimuth, not the fine grid's argmax), a divisor of 360.
  static double elevatedGridStepDeg(double grid_step_deg) { return grid_step_deg < 5.0 ? 5.0 : grid_step_deg; }
  size_t size() const { return azimuths_.size(); }                   ///< grid points
  size_t taps() const { return taps_; }                              ///< HRIR length, samples
  const std::vector<double>& azimuths() const { return azimuths_; }  ///< rad, ascending from -pi
  double gridStep() const { return grid_step_; }                     ///< rad
  /// Nearest grid index of an azimuth (any value, wrapped).
  size_t nearestIndex(double azimuth_rad) const;

  const std::vector<float>& left(size_t i) const { return left_[i]; }
  const std::vector<float>& right(size_t i) const { return right_[i]; }
  double delayLeft(size_t i) const { return delay_left_[i]; }    ///< samples
  double delayRight(size_t i) const { return delay_right_[i]; }  ///< samples
  /// Interaural time difference tau_R - tau_L at grid point i, seconds (> 0: left leads).
  double itd(size_t i) const { return (delay_right_[i] - delay_left_[i]) / sample_rate_; }

  /// HRIRs at any azimuth, interpolated from the measured ring the same way as the grid
  /// (delays and delay-aligned remainders interpolated separately). Allocates: not for a
  /// real-time loop; the renderer caches grid points instead.
  HrirPair at(double azimuth_rad) const;

  /// H_L, H_R of grid point i on DFT bins [bin_lo, bin_hi] of an fft_size-point DFT
  /// (fft_size >= taps(); the HRIR is zero-padded).
  HrtfBins frequencyResponse(size_t i, size_t fft_size, size_t bin_lo, size_t bin_hi) const;

  /// The measured ring as loaded (azimuths in rad, ascending), for tests and diagnostics.
  const std::vector<double>& measuredAzimuths() const { return measured_az_; }
  double measuredDelayLeft(size_t m) const { return measured_delay_[m][0]; }
  double measuredDelayRight(size_t m) const { return measured_delay_[m][1]; }
  /// Interaural time difference of measurement m, seconds (as itd()).
  double measuredItd(size_t m) const { return (measured_delay_[m][1] - measured_delay_[m][0]) / sample_rate_; }
  double measuredRange() const { return measured_range_; }  ///< m, source distance of the ring
  const std::vector<float>& measuredLeft(size_t m) const { return measured_left_[m]; }  ///< HRIR as loaded
  const std::vector<float>& measuredRight(size_t m) const { return measured_right_[m]; }

 private:
  HrtfSet() = default;
  void interpolate(double azimuth_rad, HrirPair* out) const;

  double sample_rate_ = 0.0;
  double elevation_ = 0.0;
  std::vector<HrtfSet> elevated_;
  size_t taps_ = 0;
  double grid_step_ = 0.0;
  double measured_range_ = 0.0;
  std::vector<double> azimuths_;
  std::vector<std::vector<float>> left_, right_;
  std::vector<double> delay_left_, delay_right_;

  // Measured ring: delays per ear, and delay-aligned spectra (on an fft of aligned_fft_ points).
  size_t aligned_fft_ = 0;
  std::vector<double> measured_az_;
  std::vector<std::array<double, 2>> measured_delay_;
  std::vector<std::vector<float>> measured_left_, measured_right_;
  std::vector<std::array<std::vector<std::complex<double>>, 2>> measured_aligned_;
  /// Per pair (m, m+1) and ear: blend aligned remainders (true) or the responses (false).
  std::vector<std::array<bool, 2>> align_pair_;
};

}  // namespace binloc
