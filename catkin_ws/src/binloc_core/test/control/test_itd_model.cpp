// The exploration ITD model: its limits against closed forms, its symmetries, the two-path
// correction, and its fit to the loaded head (fitItdModel): KEMAR's fit gives the defaults, a
// scaled KEMAR a scaled radius, a sphere of pure delays its own radius.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "binloc/control/itd_fit.h"
#include "binloc/rt/angles.h"
#include "binloc/control/itd_model.h"
#include "binloc/hrtf/hrtf_set.h"

using namespace binloc;

namespace {

ItdModelParams plainWoodworth(double radius = 0.0875) {
  ItdModelParams p;
  p.head_radius = radius;
  p.frequency_factor = 1.0;
  p.two_path_length = 0.0;
  return p;
}

Eigen::Vector2d at(double azimuth, double range) {
  return range * Eigen::Vector2d(std::cos(azimuth), std::sin(azimuth));
}

}  // namespace

TEST(ItdModel, FarFieldIsWoodworthSchlosberg) {
  // Plane-wave limit: ITD = a/c (theta_lat + sin theta_lat), theta_lat the lateral angle.
  const ItdModelParams p = plainWoodworth();
  const ItdModel model(p);
  for (double deg = -175; deg <= 180; deg += 5) {
    const double th = deg2rad(deg);
    const double lateral = std::asin(std::sin(th));
    const double expected = p.head_radius / p.speed_of_sound * (lateral + std::sin(lateral));
    EXPECT_NEAR(model.itd(at(th, 200.0)), expected, 2e-3 * 7e-4) << deg;
  }
}

TEST(ItdModel, FiniteDistanceOnTheInterauralAxis) {
  // Source on the left axis at range r: left ear straight ahead at r - a; right ear via the
  // tangent and the arc pi - acos(a / r).
  const ItdModelParams p = plainWoodworth();
  const double a = p.head_radius, c = p.speed_of_sound;
  for (double r : {0.25, 0.5, 1.0, 3.0}) {
    const double expected = (std::sqrt(r * r - a * a) + a * (kPi - std::acos(a / r)) - (r - a)) / c;
    EXPECT_NEAR(ItdModel(p).itd(at(kPi / 2, r)), expected, 1e-9) << r;
    // The two-path combination barely changes it: the far ear's two ways round are equally
    // long, and the near ear's long way (all round the head) has weight exp(-2 pi a / l) ~ 1e-5.
    ItdModelParams two = p;
    two.two_path_length = 0.05;
    EXPECT_NEAR(ItdModel(two).itd(at(kPi / 2, r)), expected, 1e-7) << r;
  }
  // Near the head the axis ITD grows (range matters): 25 cm gives a larger ITD than 3 m.
  EXPECT_GT(ItdModel(p).itd(at(kPi / 2, 0.25)), ItdModel(p).itd(at(kPi / 2, 3.0)) * 1.05);
}

TEST(ItdModel, Symmetries) {
  const ItdModel model;  // defaults
  for (double deg = 0; deg < 180; deg += 7) {
    for (double r : {0.3, 1.0, 4.0}) {
      const Eigen::Vector2d s = at(deg2rad(deg), r);
      EXPECT_NEAR(model.itd(s.x(), -s.y()), -model.itd(s), 1e-12);  // left/right antisymmetric
      EXPECT_NEAR(model.itd(-s.x(), s.y()), model.itd(s), 1e-12);   // front/back symmetric
    }
  }
  EXPECT_NEAR(model.itd(at(0.0, 2.0)), 0.0, 1e-15);
}

TEST(ItdModel, TwoPathCorrectionRemovesTheCusp) {
  auto slope = [](const ItdModel& m, double th) {
    const double h = 1e-4;
    return (m.itd(at(th + h, 2.0)) - m.itd(at(th - h, 2.0))) / (2 * h);
  };
  const double axis = kPi / 2, off = deg2rad(1.0);
  const ItdModel woodworth(plainWoodworth());
  // Shortest path only: the slope jumps from about +a/c to -a/c across the axis.
  EXPECT_GT(slope(woodworth, axis - off), 0.8 * 0.0875 / 343.0);
  EXPECT_LT(slope(woodworth, axis + off), -0.8 * 0.0875 / 343.0);
  ItdModelParams p = plainWoodworth();
  p.two_path_length = 0.05;
  const ItdModel smooth(p);
  // Both paths: a continuous slope through zero, small a degree off the axis.
  EXPECT_LT(std::abs(slope(smooth, axis - off)), 0.1 * 0.0875 / 343.0);
  EXPECT_NEAR(slope(smooth, axis - off), -slope(smooth, axis + off), 1e-9);
  // The long way round matters less away from the axis: the models differ less at 20 deg than
  // at 80 deg, and not at all on the median plane.
  auto gap = [&](double deg) {
    return std::abs(smooth.itd(at(deg2rad(deg), 2.0)) - woodworth.itd(at(deg2rad(deg), 2.0)));
  };
  EXPECT_LT(gap(20), 0.5 * gap(80));
  EXPECT_NEAR(gap(0), 0.0, 1e-15);
}

TEST(ItdModel, RejectsBadParameters) {
  ItdModelParams p;
  p.head_radius = -1.0;
  try {
    ItdModel m(p);
    FAIL() << "accepted a negative radius";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("head_radius"), std::string::npos) << e.what();
  }
  p = ItdModelParams{};
  p.frequency_factor = 2.0;
  EXPECT_FALSE(p.validate().empty());
}

// ---- Fit to the loaded head ------------------------------------------------------------------

namespace {

constexpr double kBandLo = 500.0, kBandHi = 1500.0;  // stage 1's default band

const HrtfSet& kemar() {
  static const HrtfSet set = HrtfSet::load(kDefaultSofaPath, 5.0);
  return set;
}

const ItdFit& kemarFit() {
  static const ItdFit fit = fitItdModel(kemar(), kBandLo, kBandHi);
  return fit;
}

/// Band ITDs of a set's measured ring, as the fit sees them.
std::vector<double> bandItds(const HrtfSet& set) {
  std::vector<double> out;
  for (size_t m = 0; m < set.measuredAzimuths().size(); ++m) {
    const HrirPair h = set.at(set.measuredAzimuths()[m]);  // the measurement, through the interpolation
    out.push_back(bandPhaseDelay(h.left, h.right, set.sampleRate(), kBandLo, kBandHi));
  }
  return out;
}

struct FitError {
  double rms = 0.0, max = 0.0;
};

FitError fitError(const ItdModelParams& p, const std::vector<double>& az, const std::vector<double>& itd,
                  double range) {
  const ItdModel model(p);
  FitError e;
  for (size_t i = 0; i < az.size(); ++i) {
    const double d = model.itd(at(az[i], range)) - itd[i];
    e.rms += d * d;
    e.max = std::max(e.max, std::abs(d));
  }
  e.rms = std::sqrt(e.rms / az.size());
  return e;
}

/// A head that is only delays: each ear's HRIR a windowed-sinc impulse at the plain Woodworth
/// path of a sphere of radius `a` (no diffraction, no pinna), measured every 5 deg at 1.4 m.
HrirRing sphereOfDelays(double a, double fs) {
  HrirRing ring;
  ring.sample_rate = fs;
  ring.range = 1.4;
  ring.taps = 256;
  const ItdModel woodworth(plainWoodworth(a));
  for (int deg = -175; deg <= 180; deg += 5) {
    const double az = deg2rad(deg);
    ring.azimuths.push_back(az);
    const double itd = woodworth.itd(at(az, ring.range));
    for (double delay : {40.0 - 0.5 * itd * fs, 40.0 + 0.5 * itd * fs}) {  // left, right (samples)
      std::vector<float> h(ring.taps);
      for (size_t n = 0; n < h.size(); ++n) {
        const double t = static_cast<double>(n) - delay;
        const double sinc = std::abs(t) < 1e-12 ? 1.0 : std::sin(kPi * t) / (kPi * t);
        const double window = std::abs(t) < 32.0 ? 0.5 + 0.5 * std::cos(kPi * t / 32.0) : 0.0;  // Hann, 64 taps
        h[n] = static_cast<float>(sinc * window);
      }
      (ring.left.size() < ring.azimuths.size() ? ring.left : ring.right).push_back(h);
    }
  }
  return ring;
}

}  // namespace

TEST(ItdFit, KemarLeftSourcesLeadOnTheLeftInBothMeasures) {
  const std::vector<double> band = bandItds(kemar());
  ASSERT_EQ(band.size(), 72u);
  for (size_t m = 0; m < band.size(); ++m) {
    if (std::sin(kemar().measuredAzimuths()[m]) > 0.2) {
      EXPECT_GT(kemar().measuredItd(m), 0.0) << m;
      EXPECT_GT(band[m], 0.0) << m;
    }
  }
}

TEST(ItdFit, KemarFitReproducesTheDefaults) {
  // The defaults are the KEMAR fit (the constants the paper figures were made with): radius
  // within 0.5 mm, band factor within 0.01, two-path length within 5 mm.
  const ItdFit& fit = kemarFit();
  const ItdModelParams defaults;
  std::printf(
      "KEMAR fit: head_radius %.5f m (broadband rms %.1f us), frequency_factor %.4f, two_path_length %.3f m, "
      "band rms %.1f max %.1f us\n",
      fit.params.head_radius, fit.broadband_rms * 1e6, fit.params.frequency_factor, fit.params.two_path_length,
      fit.band_rms * 1e6, fit.band_max * 1e6);
  EXPECT_NEAR(fit.params.head_radius, defaults.head_radius, 0.0005);
  EXPECT_NEAR(fit.params.frequency_factor, defaults.frequency_factor, 0.01);
  EXPECT_NEAR(fit.params.two_path_length, defaults.two_path_length, 0.005);
  EXPECT_EQ(fit.params.speed_of_sound, defaults.speed_of_sound);
  EXPECT_LT(fit.broadband_rms, 40e-6);
  // Against the band ITD the filter actually sees: within 25 us rms and 50 us everywhere (about
  // 5 deg near the boresight, less than the likelihood's width); the uncorrected Woodworth of
  // the same radius misses by more. Residuals recomputed here, independently of the fit's own.
  const std::vector<double> band = bandItds(kemar());
  const FitError fitted = fitError(fit.params, kemar().measuredAzimuths(), band, kemar().measuredRange());
  const FitError uncorrected =
      fitError(plainWoodworth(fit.params.head_radius), kemar().measuredAzimuths(), band, kemar().measuredRange());
  EXPECT_NEAR(fitted.rms, fit.band_rms, 1e-9);  // the fit reads the HRIRs as loaded, this test through at()
  EXPECT_LT(fitted.rms, 25e-6);
  EXPECT_LT(fitted.max, 50e-6);
  EXPECT_LT(fitted.rms, 0.8 * uncorrected.rms);
  EXPECT_NEAR(kemar().measuredRange(), 1.4, 1e-6);  // the MIT measurement distance
}

TEST(ItdFit, AScaledHeadGivesAScaledRadius) {
  // KEMAR 1.3 times larger: its HRIRs stretched in time by 1.3 (resampled to 1.3 x 44.1 kHz and
  // played at 44.1 kHz), so every delay, hence every ITD, grows by 1.3.
  constexpr double kScale = 1.3;
  HrirRing ring = readSofaRing(kDefaultSofaPath, kScale * 44100.0);
  ring.sample_rate = 44100.0;
  const HrtfSet big = HrtfSet::fromRing(ring, 5.0, "KEMAR x 1.3");
  // The data: the broadband ITDs scale by 1.3, within 2 % in the least-squares sense and 40 us
  // at any azimuth (not exactly: the delay estimator's 1.5 kHz band covers 1.95 kHz of the
  // original head, where its delays differ a little).
  ASSERT_EQ(big.measuredAzimuths().size(), kemar().measuredAzimuths().size());
  double xy = 0.0, xx = 0.0, worst = 0.0;
  for (size_t m = 0; m < big.measuredAzimuths().size(); ++m) {
    xy += big.measuredItd(m) * kemar().measuredItd(m);
    xx += kemar().measuredItd(m) * kemar().measuredItd(m);
    worst = std::max(worst, std::abs(big.measuredItd(m) - kScale * kemar().measuredItd(m)));
  }
  std::printf("KEMAR x 1.3 data: broadband ITD scale %.4f, largest deviation from 1.3 x %.1f us\n", xy / xx,
              worst * 1e6);
  EXPECT_NEAR(xy / xx, kScale, 0.02 * kScale);
  EXPECT_LT(worst, 40e-6);

  const ItdFit fit = fitItdModel(big, kBandLo, kBandHi);
  std::printf(
      "KEMAR x 1.3 fit: head_radius %.5f m (%.3f x KEMAR's), frequency_factor %.4f, two_path_length %.3f m, "
      "band rms %.1f max %.1f us\n",
      fit.params.head_radius, fit.params.head_radius / kemarFit().params.head_radius, fit.params.frequency_factor,
      fit.params.two_path_length, fit.band_rms * 1e6, fit.band_max * 1e6);
  EXPECT_NEAR(fit.params.head_radius / kemarFit().params.head_radius, kScale, 0.02 * kScale);
  // The fitted model follows this head's band ITDs as closely as KEMAR's follows KEMAR's, in
  // proportion (rms 1.3 x 25 us, max 1.3 x 50 us); KEMAR's own model misses them by far.
  const std::vector<double> band = bandItds(big);
  const FitError fitted = fitError(fit.params, big.measuredAzimuths(), band, big.measuredRange());
  EXPECT_LT(fitted.rms, kScale * 25e-6);
  EXPECT_LT(fitted.max, kScale * 50e-6);
  const FitError kemar_model = fitError(kemarFit().params, big.measuredAzimuths(), band, big.measuredRange());
  EXPECT_GT(kemar_model.rms, 3.0 * fitted.rms);
}

TEST(ItdFit, ASphereOfDelaysIsRecoveredExactly) {
  // A head whose ITDs are the plain Woodworth model of a 10 cm sphere: the fit finds that
  // radius, no band correction (a pure delay has the same phase delay at every frequency) and
  // matches the ITDs to a few microseconds (the fractional-delay estimate's error).
  const HrtfSet sphere = HrtfSet::fromRing(sphereOfDelays(0.100, 44100.0), 5.0, "sphere of delays");
  const ItdFit fit = fitItdModel(sphere, kBandLo, kBandHi);
  std::printf("sphere fit: head_radius %.5f m, frequency_factor %.4f, two_path_length %.3f m, band rms %.2f us\n",
              fit.params.head_radius, fit.params.frequency_factor, fit.params.two_path_length, fit.band_rms * 1e6);
  EXPECT_NEAR(fit.params.head_radius, 0.100, 0.0005);
  EXPECT_NEAR(fit.params.frequency_factor, 1.0, 0.01);
  EXPECT_LT(fit.broadband_rms, 3e-6);
  EXPECT_LT(fit.band_rms, 3e-6);
}
