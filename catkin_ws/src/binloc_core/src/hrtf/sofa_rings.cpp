#include "binloc/hrtf/sofa_rings.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <mysofa.h>

#include "binloc/hrtf/hrtf_set.h"
#include "binloc/hrtf/real_dft.h"
#include "binloc/rt/angles.h"

namespace binloc {
namespace {

std::runtime_error sofaError(const std::string& path, const std::string& problem) {
  return std::runtime_error(path + ": " + problem);
}

std::string mysofaErrorText(int err) {
  switch (err) {
    case MYSOFA_INVALID_FORMAT:
      return "not a SOFA (HDF5) file";
    case MYSOFA_UNSUPPORTED_FORMAT:
      return "unsupported SOFA format";
    case MYSOFA_READ_ERROR:
      return "read error";
    case MYSOFA_INVALID_ATTRIBUTES:
      return "invalid SOFA attributes (wrong convention?)";
    case MYSOFA_INVALID_DIMENSIONS:
      return "invalid SOFA dimensions";
    case MYSOFA_INVALID_RECEIVER_POSITIONS:
      return "invalid receiver positions";
    case MYSOFA_ONLY_EMITTER_WITH_ECI_SUPPORTED:
      return "unsupported emitter layout";
    case MYSOFA_ONLY_SOURCES_WITH_MC_SUPPORTED:
      return "unsupported source layout";
    default:
      return "libmysofa error " + std::to_string(err);
  }
}

struct SofaDeleter {
  void operator()(MYSOFA_HRTF* h) const { mysofa_free(h); }
};

struct Measured {
  double az;     // rad
  size_t index;  // in the file (then in the compacted data)
  double range;  // m
};

// Measurements of one elevation, ascending in azimuth, duplicates of an azimuth dropped.
struct MeasuredRing {
  double elevation_deg = 0.0;
  std::vector<Measured> measured;
};

std::vector<MeasuredRing> groupRings(const MYSOFA_HRTF& sofa) {
  std::vector<std::pair<double, Measured>> all;  // (elevation deg, measurement)
  for (size_t m = 0; m < sofa.M; ++m) {
    const float* pos = sofa.SourcePosition.values + 3 * m;
    all.push_back({pos[1], {wrapAngle(deg2rad(pos[0])), m, pos[2]}});
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<MeasuredRing> rings;
  for (size_t i = 0; i < all.size();) {
    size_t j = i;
    double sum = 0.0;
    while (j < all.size() && all[j].first - all[i].first <= 2.0 * kRingElevationToleranceDeg) sum += all[j++].first;
    MeasuredRing ring;
    ring.elevation_deg = sum / static_cast<double>(j - i);
    for (size_t k = i; k < j; ++k) ring.measured.push_back(all[k].second);
    std::sort(ring.measured.begin(), ring.measured.end(),
              [](const Measured& a, const Measured& b) { return a.az < b.az; });
    ring.measured.erase(std::unique(ring.measured.begin(), ring.measured.end(),
                                    [](const Measured& a, const Measured& b) { return b.az - a.az < 1e-9; }),
                        ring.measured.end());
    if (ring.measured.size() >= kMinRingMeasurements) rings.push_back(std::move(ring));
    i = j;
  }
  return rings;
}

// How a requested elevation is made: one measured ring, or two blended with weight w on `above`.
struct RingSource {
  size_t below = 0, above = 0;
  double weight = 0.0;
};

std::optional<RingSource> ringSource(const std::vector<MeasuredRing>& rings, double elevation_deg) {
  for (size_t r = 0; r < rings.size(); ++r)
    if (std::abs(rings[r].elevation_deg - elevation_deg) <= kRingElevationToleranceDeg) return RingSource{r, r, 0.0};
  for (size_t r = 0; r + 1 < rings.size(); ++r) {
    const double lo = rings[r].elevation_deg, hi = rings[r + 1].elevation_deg;
    if (lo < elevation_deg && elevation_deg < hi && hi - lo <= kMaxRingGapDeg)
      return RingSource{r, r + 1, (elevation_deg - lo) / (hi - lo)};
  }
  return std::nullopt;
}

HrirRing extractRing(const MYSOFA_HRTF& sofa, const MeasuredRing& measured) {
  HrirRing out;
  out.sample_rate = sofa.DataSamplingRate.values[0];
  out.taps = sofa.N;
  out.elevation = deg2rad(measured.elevation_deg);
  for (const Measured& m : measured.measured) {
    out.azimuths.push_back(m.az);
    out.range += m.range / static_cast<double>(measured.measured.size());
    const float* h = sofa.DataIR.values + m.index * 2 * out.taps;
    out.left.emplace_back(h, h + out.taps);
    out.right.emplace_back(h + out.taps, h + 2 * out.taps);
  }
  return out;
}

// (1 - w) a + w b of two responses with broadband delays da, db: their delay-aligned remainders
// blended, then delayed by the blended delay (2x zero-padded DFT: no wrap-around).
std::vector<float> blendResponses(const std::vector<float>& a, double da, const std::vector<float>& b, double db,
                                  double w) {
  const size_t taps = a.size(), fft = 2 * taps;
  std::vector<std::complex<double>> x = realDft(a.data(), taps, fft);
  const std::vector<std::complex<double>> y = realDft(b.data(), taps, fft);
  const double delay = (1.0 - w) * da + w * db;
  for (size_t k = 0; k < x.size(); ++k) {
    const double omega = 2.0 * kPi * static_cast<double>(k) / static_cast<double>(fft);
    x[k] =
        ((1.0 - w) * x[k] * std::polar(1.0, omega * (da - delay)) + w * y[k] * std::polar(1.0, omega * (db - delay)));
  }
  return inverseRealDft(x, fft, taps);
}

HrirRing blendRings(const HrirRing& below, const HrirRing& above, double w, const std::string& path) {
  // One grid point is enough: only at() is used, which interpolates the measured ring itself.
  const HrtfSet lo = HrtfSet::fromRing(below, 360.0, path), hi = HrtfSet::fromRing(above, 360.0, path);
  HrirRing out;
  out.sample_rate = below.sample_rate;
  out.taps = below.taps;
  out.range = (1.0 - w) * below.range + w * above.range;
  out.elevation = (1.0 - w) * below.elevation + w * above.elevation;
  out.azimuths = (below.azimuths.size() >= above.azimuths.size() ? below : above).azimuths;
  for (const double az : out.azimuths) {
    const HrirPair a = lo.at(az), b = hi.at(az);
    out.left.push_back(blendResponses(a.left, a.delay_left, b.left, b.delay_left, w));
    out.right.push_back(blendResponses(a.right, a.delay_right, b.right, b.delay_right, w));
  }
  return out;
}

std::string elevationsText(const std::vector<MeasuredRing>& rings) {
  std::ostringstream s;
  for (size_t r = 0; r < rings.size(); ++r) s << (r ? ", " : "") << rings[r].elevation_deg;
  return rings.empty() ? std::string("none") : s.str();
}

// readSofaRings; `file_rings` gets the elevations of the file's rings, for error messages.
std::vector<HrirRing> readRings(const std::string& path, double sample_rate, const std::vector<double>& elevations_deg,
                                std::string* file_rings) {
  if (!std::ifstream(path)) throw sofaError(path, "cannot open SOFA file (missing or unreadable)");
  int err = 0;
  std::unique_ptr<MYSOFA_HRTF, SofaDeleter> sofa(mysofa_load(path.c_str(), &err));
  if (!sofa || err != MYSOFA_OK) throw sofaError(path, "cannot read SOFA file: " + mysofaErrorText(err));

  const char* convention = mysofa_getAttribute(sofa->attributes, const_cast<char*>("SOFAConventions"));
  if (!convention || std::string(convention) != "SimpleFreeFieldHRIR")
    throw sofaError(path, std::string("wrong SOFA convention '") + (convention ? convention : "none") +
                              "' (need SimpleFreeFieldHRIR)");
  if (sofa->R != 2) throw sofaError(path, "need 2 receivers (left, right ears), file has " + std::to_string(sofa->R));
  if (sofa->E != 1) throw sofaError(path, "need 1 emitter, file has " + std::to_string(sofa->E));
  // Receiver 0 must be the left ear (+y); SOFA receiver positions are cartesian.
  if (sofa->ReceiverPosition.elements >= 6 && !(sofa->ReceiverPosition.values[1] > sofa->ReceiverPosition.values[4]))
    throw sofaError(path, "receiver 0 is not the left ear (+y); ear order unsupported");
  err = mysofa_check(sofa.get());
  if (err != MYSOFA_OK) throw sofaError(path, "SOFA consistency check failed: " + mysofaErrorText(err));
  mysofa_tospherical(sofa.get());  // source positions as (azimuth deg, elevation deg, radius)

  std::vector<MeasuredRing> rings = groupRings(*sofa);
  *file_rings = elevationsText(rings);
  std::vector<std::optional<RingSource>> sources;
  std::vector<bool> needed(rings.size(), false);
  for (const double e : elevations_deg) {
    sources.push_back(ringSource(rings, e));
    if (sources.back()) needed[sources.back()->below] = needed[sources.back()->above] = true;
  }
  // Only the rings needed are kept and resampled (libmysofa resamples every measurement it
  // holds: all 710 of the KEMAR file, ~15 times the work of one ring): their responses are
  // moved to the front of the data and M shortened.
  const size_t block = 2 * sofa->N;
  std::vector<float> compact;
  size_t kept = 0;
  for (size_t r = 0; r < rings.size(); ++r) {
    if (!needed[r]) continue;
    for (Measured& m : rings[r].measured) {
      compact.insert(compact.end(), sofa->DataIR.values + m.index * block, sofa->DataIR.values + (m.index + 1) * block);
      m.index = kept++;
    }
  }
  std::copy(compact.begin(), compact.end(), sofa->DataIR.values);
  sofa->M = static_cast<unsigned>(kept);
  sofa->DataIR.elements = static_cast<unsigned>(compact.size());
  if (kept > 0 && sample_rate > 0.0 && sample_rate != sofa->DataSamplingRate.values[0]) {
    err = mysofa_resample(sofa.get(), static_cast<float>(sample_rate));
    if (err != MYSOFA_OK) throw sofaError(path, "cannot resample HRIRs: " + mysofaErrorText(err));
  }

  std::vector<HrirRing> out;
  for (const auto& source : sources) {
    if (!source) continue;
    if (source->below == source->above) {
      out.push_back(extractRing(*sofa, rings[source->below]));
    } else {
      out.push_back(blendRings(extractRing(*sofa, rings[source->below]), extractRing(*sofa, rings[source->above]),
                               source->weight, path));
    }
  }
  return out;
}

}  // namespace

std::vector<HrirRing> readSofaRings(const std::string& path, double sample_rate,
                                    const std::vector<double>& elevations_deg) {
  std::string file_rings;
  return readRings(path, sample_rate, elevations_deg, &file_rings);
}

HrirRing readSofaRing(const std::string& path, double sample_rate, double elevation_deg) {
  std::string file_rings;
  std::vector<HrirRing> rings = readRings(path, sample_rate, {elevation_deg}, &file_rings);
  if (rings.empty()) {
    std::ostringstream s;
    s << (elevation_deg == 0.0 ? std::string("no horizontal ring")
                               : "no ring at elevation " + std::to_string(elevation_deg) + " deg")
      << ": no ring of at least " << kMinRingMeasurements << " measurements there, nor one on each side within "
      << kMaxRingGapDeg << " deg to blend it from (the file's rings: " << file_rings << " deg)";
    throw sofaError(path, s.str());
  }
  return std::move(rings.front());
}

}  // namespace binloc
