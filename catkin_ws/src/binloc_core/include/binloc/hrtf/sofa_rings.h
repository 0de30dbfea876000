#pragma once
// Rings of constant elevation read from an AES69 SOFA file (SimpleFreeFieldHRIR, libmysofa).
//
// The file's measurements are grouped by elevation (within kRingElevationToleranceDeg); a group
// of at least kMinRingMeasurements directions is a ring, whatever its azimuth steps (the MIT
// KEMAR has rings every 10 deg with 5 to 8.6 deg steps; other databases use other grids). A ring
// at an elevation the file did not measure is blended from the two measured rings around it
// (at most kMaxRingGapDeg apart): at each azimuth of the denser of the two, each ring's
// responses are interpolated in azimuth (HrtfSet::at), then blended linearly in elevation with
// each ear's broadband delay and its delay-aligned remainder blended separately, as HrtfSet
// blends in azimuth, so the interaural delay is not smeared. The ring's source distance is
// blended the same way.
#include <string>
#include <vector>

namespace binloc {

/// Elevations within this of each other belong to one ring, deg.
constexpr double kRingElevationToleranceDeg = 0.5;
/// Fewest measurements of a ring (the interpolation round the head needs them).
constexpr size_t kMinRingMeasurements = 8;
/// Largest elevation gap a ring is blended across, deg.
constexpr double kMaxRingGapDeg = 30.0;

/// A ring of constant elevation of a measured head: what an HRTF set is made from (a SOFA
/// file's measurements at one elevation, or a head a test builds).
struct HrirRing {
  double sample_rate = 0.0;                     ///< Hz
  double range = 0.0;                           ///< m, distance of the sources from the head centre
  double elevation = 0.0;                       ///< rad, above the horizontal plane of the ears
  size_t taps = 0;                              ///< HRIR length, samples
  std::vector<double> azimuths;                 ///< rad, ascending in (-pi, pi]
  std::vector<std::vector<float>> left, right;  ///< per measurement, `taps` each
};

/// The ring of a SOFA file at `elevation_deg` (measured, or blended from the rings around it),
/// resampled to `sample_rate` when > 0. Throws std::runtime_error naming the file and the
/// problem: missing, unreadable, wrong convention (not SimpleFreeFieldHRIR, not 2 receivers),
/// ears in an unexpected order, or no ring at or around that elevation ("no horizontal ring"
/// for 0, with the elevations the file has).
HrirRing readSofaRing(const std::string& path, double sample_rate = 0.0, double elevation_deg = 0.0);

/// The rings at each of `elevations_deg` that the file holds or brackets, in the order asked;
/// the others are left out (compare the rings' elevations). One read and one resampling for all.
std::vector<HrirRing> readSofaRings(const std::string& path, double sample_rate,
                                    const std::vector<double>& elevations_deg);

}  // namespace binloc
