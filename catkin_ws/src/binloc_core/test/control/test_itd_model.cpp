// The exploration ITD model: its limits against closed forms, its symmetries, the two-path
// correction, and its fit to the MIT KEMAR HRIRs (which sets the defaults).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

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

Eigen::Vector2d at(double azimuth, double range) { return range * Eigen::Vector2d(std::cos(azimuth), std::sin(azimuth)); }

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
  auto gap = [&](double deg) { return std::abs(smooth.itd(at(deg2rad(deg), 2.0)) - woodworth.itd(at(deg2rad(deg), 2.0))); };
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

// ---- Fit to the MIT KEMAR HRIRs -------------------------------------------------------------

namespace {

constexpr double kSofaRange = 1.4;  // m: the MIT KEMAR measurement distance

struct KemarItds {
  std::vector<double> azimuth, broadband, band;
};

/// Interaural phase delay over [lo, hi] Hz, weighted by the cross-spectrum magnitude.
double bandPhaseDelay(const std::vector<float>& left, const std::vector<float>& right, double fs, double lo,
                      double hi) {
  double sum = 0.0, weight = 0.0, previous = 0.0, unwrap = 0.0;
  bool first = true;
  for (double f = lo; f <= hi; f += 10.0) {
    std::complex<double> hl = 0.0, hr = 0.0;
    for (size_t n = 0; n < left.size(); ++n) {
      const std::complex<double> e = std::polar(1.0, -2.0 * kPi * f * n / fs);
      hl += double(left[n]) * e;
      hr += double(right[n]) * e;
    }
    const std::complex<double> cross = std::conj(hl) * hr;  // phase -2 pi f (t_R - t_L)
    double phase = std::arg(cross);
    if (!first) {
      while (phase + unwrap - previous > kPi) unwrap -= 2 * kPi;
      while (phase + unwrap - previous < -kPi) unwrap += 2 * kPi;
    }
    phase += unwrap;
    previous = phase;
    first = false;
    sum += std::abs(cross) * (-phase / (2 * kPi * f));
    weight += std::abs(cross);
  }
  return sum / weight;
}

const KemarItds& kemar() {
  static const KemarItds k = [] {
    KemarItds out;
    const HrtfSet set = HrtfSet::load(kDefaultSofaPath, 5.0);
    const double fs = set.sampleRate();
    for (size_t m = 0; m < set.measuredAzimuths().size(); ++m) {
      out.azimuth.push_back(set.measuredAzimuths()[m]);
      out.broadband.push_back((set.measuredDelayRight(m) - set.measuredDelayLeft(m)) / fs);
    }
    // The 5-deg grid coincides with the measured ring: its HRIRs are the measured ones.
    for (double az : out.azimuth) {
      const size_t i = set.nearestIndex(az);
      out.band.push_back(bandPhaseDelay(set.left(i), set.right(i), fs, 500.0, 1500.0));
    }
    return out;
  }();
  return k;
}

struct FitError {
  double rms = 0.0, max = 0.0;
};

FitError fitError(const ItdModelParams& p, const std::vector<double>& az, const std::vector<double>& itd) {
  const ItdModel model(p);
  FitError e;
  for (size_t i = 0; i < az.size(); ++i) {
    const double d = model.itd(at(az[i], kSofaRange)) - itd[i];
    e.rms += d * d;
    e.max = std::max(e.max, std::abs(d));
  }
  e.rms = std::sqrt(e.rms / az.size());
  return e;
}

}  // namespace

TEST(ItdModel, KemarDataLookRight) {
  const KemarItds& k = kemar();
  ASSERT_EQ(k.azimuth.size(), 72u);
  for (size_t i = 0; i < k.azimuth.size(); ++i) {
    // Left sources reach the left ear first, in both measures.
    if (std::sin(k.azimuth[i]) > 0.2) {
      EXPECT_GT(k.broadband[i], 0.0) << k.azimuth[i];
      EXPECT_GT(k.band[i], 0.0) << k.azimuth[i];
    }
  }
}

TEST(ItdModel, DefaultsAreTheKemarFit) {
  const KemarItds& k = kemar();
  // 1) Head radius: plain finite-distance Woodworth (high-frequency model, A&H) against the
  //    broadband delays, least squares over a 0.5 mm grid.
  double best_a = 0.0, best_rms = 1e9;
  for (double a = 0.070; a <= 0.110; a += 0.0005) {
    const double rms = fitError(plainWoodworth(a), k.azimuth, k.broadband).rms;
    if (rms < best_rms) best_rms = rms, best_a = a;
  }
  const ItdModelParams defaults;
  std::printf("KEMAR broadband fit: head_radius = %.4f m, rms %.1f us\n", best_a, best_rms * 1e6);
  EXPECT_NEAR(defaults.head_radius, best_a, 0.00051);
  EXPECT_LT(best_rms, 40e-6);

  // 2) Band corrections at that radius: frequency factor (0.01 grid) and two-path length.
  double best_k = 0.0, best_l = 0.0;
  best_rms = 1e9;
  for (double kf = 1.0; kf <= 1.4001; kf += 0.01)
    for (double l : {0.0, 0.01, 0.02, 0.03, 0.05, 0.08}) {
      ItdModelParams p = plainWoodworth(defaults.head_radius);
      p.frequency_factor = kf;
      p.two_path_length = l;
      const double rms = fitError(p, k.azimuth, k.band).rms;
      if (rms < best_rms) best_rms = rms, best_k = kf, best_l = l;
    }
  std::printf("KEMAR 0.5-1.5 kHz fit: frequency_factor = %.2f, two_path_length = %.2f m, rms %.1f us\n", best_k,
              best_l, best_rms * 1e6);
  EXPECT_NEAR(defaults.frequency_factor, best_k, 0.0051);
  EXPECT_NEAR(defaults.two_path_length, best_l, 1e-9);

  // 3) The default model against the band ITD the filter actually sees: within 25 us rms and
  //    50 us everywhere (about 5 deg near the boresight, less than the likelihood's width);
  //    the uncorrected Woodworth misses by more.
  const FitError fitted = fitError(defaults, k.azimuth, k.band);
  const FitError uncorrected = fitError(plainWoodworth(defaults.head_radius), k.azimuth, k.band);
  std::printf("band ITD error: corrected rms %.1f max %.1f us; plain Woodworth rms %.1f max %.1f us\n",
              fitted.rms * 1e6, fitted.max * 1e6, uncorrected.rms * 1e6, uncorrected.max * 1e6);
  EXPECT_LT(fitted.rms, 25e-6);
  EXPECT_LT(fitted.max, 50e-6);
  EXPECT_LT(fitted.rms, 0.8 * uncorrected.rms);
}
