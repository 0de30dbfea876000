#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "binloc/rt/angles.h"
#include "binloc/hrtf/broadband_delay.h"
#include "binloc/hrtf/real_dft.h"
#include "binloc/hrtf/hrtf_set.h"
#include "edited_sofa.h"

namespace binloc {
namespace {

const HrtfSet& kemar() {
  static const HrtfSet set = HrtfSet::load(kDefaultSofaPath, 1.0);
  return set;
}

TEST(HrtfSet, LoadsTheKemarRingOnAOneDegreeGrid) {
  const HrtfSet& h = kemar();
  EXPECT_DOUBLE_EQ(h.sampleRate(), 44100.0);
  EXPECT_EQ(h.taps(), 512u);
  ASSERT_EQ(h.size(), 360u);
  EXPECT_EQ(h.measuredAzimuths().size(), 72u);  // elevation 0 every 5 deg
  for (double az : h.azimuths()) {
    EXPECT_GT(az, -kPi);
    EXPECT_LE(az, kPi + 1e-12);
  }
  EXPECT_NEAR(h.azimuths()[h.nearestIndex(deg2rad(37.2))], deg2rad(37.0), 1e-9);
  EXPECT_NEAR(h.azimuths()[h.nearestIndex(deg2rad(-180.0))], kPi, 1e-9);
}

// REP-103: +90 deg is the left; the left ear hears it first. The ITD is antisymmetric
// (the KEMAR file is left/right symmetric) and grows to about 0.65 ms at the side.
TEST(HrtfSet, InterauralDelayFollowsTheHeadFrameConvention) {
  const HrtfSet& h = kemar();
  const double itd_left = h.itd(h.nearestIndex(deg2rad(90)));
  EXPECT_GT(itd_left, 0.5e-3);
  EXPECT_LT(itd_left, 0.8e-3);
  EXPECT_NEAR(h.itd(h.nearestIndex(0.0)), 0.0, 1.0 / h.sampleRate());
  for (double deg = 5; deg < 180; deg += 5)
    EXPECT_NEAR(h.itd(h.nearestIndex(deg2rad(deg))), -h.itd(h.nearestIndex(deg2rad(-deg))), 0.5 / h.sampleRate())
        << deg;
}

// Grid points that coincide with measurements are the measurements themselves; delays of the
// grid move smoothly (never jump by a sample between 1-degree neighbours).
TEST(HrtfSet, InterpolationIsExactAtMeasurementsAndSmoothBetween) {
  const HrtfSet& h = kemar();
  for (size_t m = 0; m < h.measuredAzimuths().size(); ++m) {
    const size_t i = h.nearestIndex(h.measuredAzimuths()[m]);
    EXPECT_NEAR(h.delayLeft(i), h.measuredDelayLeft(m), 1e-9);
    EXPECT_NEAR(h.delayRight(i), h.measuredDelayRight(m), 1e-9);
    EXPECT_NEAR(broadbandDelay(h.left(i).data(), h.taps(), h.sampleRate()), h.measuredDelayLeft(m), 1e-6);
  }
  for (size_t i = 0; i < h.size(); ++i) {
    const size_t j = (i + 1) % h.size();
    EXPECT_LT(std::abs(h.delayLeft(j) - h.delayLeft(i)), 1.0) << i;
    EXPECT_LT(std::abs(h.delayRight(j) - h.delayRight(i)), 1.0) << i;
  }
}

// Between two measurements the interpolated HRIR carries the interpolated delay (measured
// back on the produced response with the same estimator), where a plain average of two
// responses with different delays would carry two smeared onsets. In the head shadow
// (contralateral ear) the two aligned remainders differ most, so their blend's own delay is
// allowed half a sample (11 us) of departure; on the lit side 0.15 sample.
TEST(HrtfSet, InterpolationPreservesTheBroadbandDelay) {
  const HrtfSet& h = kemar();
  for (double deg : {42.5, 62.5, 97.5, -122.5}) {
    const HrirPair p = h.at(deg2rad(deg));
    const double lit = deg > 0 ? 0.15 : 0.5, shadow = deg > 0 ? 0.5 : 0.15;
    EXPECT_NEAR(broadbandDelay(p.left.data(), p.left.size(), h.sampleRate()), p.delay_left, lit) << deg;
    EXPECT_NEAR(broadbandDelay(p.right.data(), p.right.size(), h.sampleRate()), p.delay_right, shadow) << deg;
    const HrirPair a = h.at(deg2rad(deg - 2.5)), b = h.at(deg2rad(deg + 2.5));
    EXPECT_NEAR(p.delay_right, 0.5 * (a.delay_right + b.delay_right), 1e-9);
    // The peak of the interpolated response is as high as its neighbours' (no smearing).
    auto peak = [](const std::vector<float>& x) {
      float m = 0;
      for (float v : x) m = std::max(m, std::abs(v));
      return m;
    };
    EXPECT_GT(peak(p.right), 0.8 * std::min(peak(a.right), peak(b.right))) << deg;
  }
}

TEST(BroadbandDelay, RecoversAFractionalDelayOfAKnownResponse) {
  // A damped resonance delayed by 17.3 samples (band-limited fractional delay by DFT phase).
  const size_t n = 256, fft = 1024;
  std::vector<float> h(n, 0.0f);
  for (size_t i = 0; i < 40; ++i) h[i] = static_cast<float>(std::exp(-0.15 * i) * std::cos(0.7 * i));
  auto spectrum = realDft(h.data(), n, fft);
  for (size_t k = 0; k < spectrum.size(); ++k) spectrum[k] *= std::polar(1.0, -2.0 * kPi * k * 17.3 / fft);
  const double fs = 44100;
  const double base = broadbandDelay(h.data(), n, fs);
  const std::vector<float> delayed = inverseRealDft(spectrum, fft, n);
  EXPECT_NEAR(broadbandDelay(delayed.data(), n, fs) - base, 17.3, 0.05);
  EXPECT_NEAR(broadbandDelay(delayed.data(), n, fs, fs / 2) - broadbandDelay(h.data(), n, fs, fs / 2), 17.3, 0.05);
}

void expectLoadError(const std::string& path, const std::string& what) {
  try {
    HrtfSet::load(path);
    FAIL() << "no error for " << path;
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

TEST(HrtfSetErrors, MissingFile) { expectLoadError("/tmp/binloc_no_such.sofa", "cannot open"); }

TEST(HrtfSetErrors, NotASofaFile) {
  const std::string path = "/tmp/binloc_test_not_sofa.sofa";
  std::ofstream(path) << "plain text\n";
  expectLoadError(path, "cannot read SOFA");
  std::remove(path.c_str());
}

// The KEMAR file with its SOFAConventions attribute renamed (same length, byte patch).
TEST(HrtfSetErrors, WrongConvention) {
  std::ifstream in(kDefaultSofaPath, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = bytes.find("SimpleFreeFieldHRIR");
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, 19, "SimpleFreeFieldHRTF");
  const std::string path = "/tmp/binloc_test_wrong_convention.sofa";
  std::ofstream(path, std::ios::binary) << bytes;
  expectLoadError(path, "convention");
  std::remove(path.c_str());
}

using testing::editedKemar;

TEST(HrtfSetErrors, NoHorizontalRing) {
  // Rings from 34 to 86 deg only: nothing at 0 deg, nothing below to blend it from.
  const std::string path = "/tmp/binloc_test_no_ring.sofa";
  if (!editedKemar(path, "p = f['SourcePosition']; a = p[:]; a[:, 1] = 50 + 0.4 * a[:, 1]; p[...] = a"))
    GTEST_SKIP() << "no h5py";
  expectLoadError(path, "no horizontal ring");
  expectLoadError(path, "the file's rings: 34, 38");
  std::remove(path.c_str());
}

// Maximum |ITD| of a set's grid, s.
double largestItd(const HrtfSet& set) {
  double out = 0.0;
  for (size_t i = 0; i < set.size(); ++i) out = std::max(out, std::abs(set.itd(i)));
  return out;
}

// A file without measurements at 0 deg (the KEMAR's horizontal ring moved up to the pole):
// its horizontal ring is blended from the rings at -10 and +10 deg. Against the measured ring:
// ITD within 40 us everywhere (the +-10 deg rings' lateral angles are up to 1.5 % smaller, the
// largest ITDs 30-40 us smaller), and in band (500-1500 Hz) nearer the truth than either ring
// it is blended from in most directions (measured: 65 of 72) and in sum (0.8 times the nearer one).
TEST(HrtfSet, AHorizontalRingIsBlendedFromTheRingsAroundIt) {
  const std::string path = "/tmp/binloc_test_blended_ring.sofa";
  if (!editedKemar(path, "p = f['SourcePosition']; a = p[:]; a[abs(a[:, 1]) < 0.1, 1] = 90; p[...] = a"))
    GTEST_SKIP() << "no h5py";
  const HrtfSet blended = HrtfSet::load(path, 5.0);
  std::remove(path.c_str());
  EXPECT_EQ(blended.elevation(), 0.0);
  ASSERT_EQ(blended.measuredAzimuths().size(), 72u);  // the +-10 deg rings' azimuths
  const HrtfSet below = HrtfSet::fromRing(readSofaRing(kDefaultSofaPath, 0.0, -10.0), 5.0, "-10");
  const HrtfSet above = HrtfSet::fromRing(readSofaRing(kDefaultSofaPath, 0.0, 10.0), 5.0, "+10");
  const HrtfSet& full = kemar();
  const size_t fft = 1024, lo = 12, hi = 34;
  const auto error = [&](const HrirPair& a, const HrirPair& b) {
    double err = 0, ref = 0;
    for (int ear = 0; ear < 2; ++ear) {
      const auto X = realDft((ear ? a.right : a.left).data(), a.left.size(), fft);
      const auto Y = realDft((ear ? b.right : b.left).data(), b.left.size(), fft);
      for (size_t k = lo; k <= hi; ++k) err += std::norm(X[k] - Y[k]), ref += std::norm(Y[k]);
    }
    return err / ref;
  };
  int nearer = 0, directions = 0;
  double sum_blended = 0, sum_below = 0, sum_above = 0;
  for (double deg = -175; deg <= 180; deg += 5, ++directions) {
    const HrirPair a = blended.at(deg2rad(deg)), truth = full.at(deg2rad(deg));
    EXPECT_NEAR((a.delay_right - a.delay_left) / full.sampleRate(),
                (truth.delay_right - truth.delay_left) / full.sampleRate(), 40e-6)
        << deg;
    const double e = error(a, truth), e_below = error(below.at(deg2rad(deg)), truth),
                 e_above = error(above.at(deg2rad(deg)), truth);
    nearer += e < std::min(e_below, e_above);
    sum_blended += e;
    sum_below += e_below;
    sum_above += e_above;
  }
  std::printf("blended horizontal ring: in-band error %.3f (rings at -10: %.3f, +10: %.3f), nearer in %d of %d\n",
              sum_blended / directions, sum_below / directions, sum_above / directions, nearer, directions);
  EXPECT_GE(nearer, directions * 3 / 4);
  EXPECT_LT(sum_blended, 0.9 * std::min(sum_below, sum_above));
}

// Elevated rings: measured ones are the file's responses on a 5-deg grid; one between two
// measured rings (45 deg, between 40 and 50) is blended; those outside the file are left out.
// The interaural delays shrink with elevation (the lateral angle does).
TEST(HrtfSet, ElevatedRingsAreLoadedAsAsked) {
  const HrtfSet set = HrtfSet::load(kDefaultSofaPath, 1.0, 0.0, {40.0, -20.0, 0.0, 45.0, 20.0, -85.0});
  ASSERT_EQ(set.elevated().size(), 4u);
  const double expected[] = {-20.0, 20.0, 40.0, 45.0};
  for (size_t r = 0; r < 4; ++r) {
    const HrtfSet& ring = set.elevated()[r];
    EXPECT_NEAR(rad2deg(ring.elevation()), expected[r], 1e-9);
    EXPECT_EQ(ring.gridStep(), deg2rad(5.0));
    EXPECT_EQ(ring.size(), 72u);
    EXPECT_TRUE(ring.elevated().empty());
  }
  const HrirRing measured = readSofaRing(kDefaultSofaPath, 0.0, 20.0);
  ASSERT_EQ(set.elevated()[1].measuredAzimuths().size(), measured.azimuths.size());
  for (size_t m = 0; m < measured.azimuths.size(); m += 9)
    EXPECT_EQ(set.elevated()[1].measuredLeft(m), measured.left[m]);
  EXPECT_EQ(set.elevated()[3].measuredAzimuths().size(), 56u);  // the 40 deg ring's azimuths (denser than 50's)
  const double horizontal = largestItd(set), at40 = largestItd(set.elevated()[2]), at45 = largestItd(set.elevated()[3]);
  std::printf("largest ITD: %.0f us at 0 deg, %.0f us at 40 deg, %.0f us at 45 deg\n", horizontal * 1e6, at40 * 1e6,
              at45 * 1e6);
  EXPECT_LT(at40, 0.95 * horizontal);
  EXPECT_LT(at45, at40);
  EXPECT_GT(at45, 0.6 * horizontal);
}

// Irregular azimuth steps (measurements of the horizontal ring dropped here and there, gaps of
// 5 to 20 deg): the set loads and still reproduces the dropped directions' ITDs within 40 us.
TEST(HrtfSet, IrregularAzimuthStepsAreInterpolated) {
  const std::string path = "/tmp/binloc_test_irregular_ring.sofa";
  if (!editedKemar(path,
                   "p = f['SourcePosition']; a = p[:]; m = (abs(a[:, 1]) < 0.1) & "
                   "(((a[:, 0] > 12) & (a[:, 0] < 28)) | (a[:, 0] == 100) | ((a[:, 0] > 200) & (a[:, 0] < 232))); "
                   "a[m, 1] = 2.5; p[...] = a"))
    GTEST_SKIP() << "no h5py";
  const HrtfSet irregular = HrtfSet::load(path, 1.0);
  std::remove(path.c_str());
  EXPECT_EQ(irregular.measuredAzimuths().size(), 72u - 3 - 1 - 6);
  for (double deg : {15.0, 20.0, 25.0, 100.0, 205.0, 215.0, 230.0}) {
    const size_t i = irregular.nearestIndex(deg2rad(deg));
    EXPECT_NEAR(irregular.itd(i), kemar().itd(kemar().nearestIndex(deg2rad(deg))), 40e-6) << deg;
  }
}

// A head measured at 48 kHz and 1 m (the KEMAR data relabelled: a head 44.1/48 the size),
// loaded at 44.1 kHz: resampled, its ITDs 0.919 times KEMAR's, its measurement distance 1 m.
TEST(HrtfSet, OtherRatesAndDistancesLoad) {
  const std::string path = "/tmp/binloc_test_48k_1m.sofa";
  if (!editedKemar(path,
                   "f['Data.SamplingRate'][...] = 48000; p = f['SourcePosition']; a = p[:]; a[:, 2] = 1.0; "
                   "p[...] = a"))
    GTEST_SKIP() << "no h5py";
  const HrtfSet other = HrtfSet::load(path, 1.0, 44100.0, {20.0});
  std::remove(path.c_str());
  EXPECT_EQ(other.sampleRate(), 44100.0);
  EXPECT_NEAR(other.measuredRange(), 1.0, 1e-6);
  ASSERT_EQ(other.elevated().size(), 1u);
  EXPECT_EQ(other.elevated()[0].sampleRate(), 44100.0);
  const double ratio = largestItd(other) / largestItd(kemar());
  std::printf("48 kHz head at 44.1 kHz: largest ITD ratio %.4f (expected %.4f)\n", ratio, 44100.0 / 48000.0);
  EXPECT_NEAR(ratio, 44100.0 / 48000.0, 0.02);
}

TEST(HrtfSetErrors, EarsInTheWrongOrder) {
  const std::string path = "/tmp/binloc_test_swapped_receivers.sofa";
  if (!editedKemar(path, "p = f['ReceiverPosition']; a = p[:]; a[:, 1] *= -1; p[...] = a")) GTEST_SKIP() << "no h5py";
  expectLoadError(path, "receiver 0 is not the left ear");
  std::remove(path.c_str());
}

// Azimuths mirrored (clockwise instead of SOFA's counter-clockwise): the data check at load
// sees the right ear lead for the "+90 deg" source.
TEST(HrtfSetErrors, AzimuthConventionCheckedAgainstTheData) {
  const std::string path = "/tmp/binloc_test_mirrored_azimuth.sofa";
  if (!editedKemar(path, "p = f['SourcePosition']; a = p[:]; a[:, 0] = (360 - a[:, 0]) % 360; p[...] = a"))
    GTEST_SKIP() << "no h5py";
  expectLoadError(path, "does not lead");
  std::remove(path.c_str());
}

// Leave-one-out: from a ring thinned to 10 deg (every other measurement moved off the
// horizontal plane), the interpolation at the 36 held-out directions must reproduce the
// measured HRIRs: ITD within half a sample (11 us; the ITD curve bends near 95 deg, which a
// linear delay interpolation over 10 deg misses by up to 11 us), in-band (500-1500 Hz) error
// below -27 dB; above 1.5 kHz, where a naive average of the two neighbours smears the onsets:
// better than that average in most directions (measured 24 of 36, by 10x to 35x near the front
// and back), 0.53x its summed error, and never worse than twice it (in the shadowed ear near
// 75-125 deg neither delay model fits; see HrtfSet::load).
TEST(HrtfSet, HeldOutMeasurementsAreReproducedBetterThanByAveraging) {
  const std::string path = "/tmp/binloc_test_ring_10deg.sofa";
  if (!editedKemar(path,
                   "p = f['SourcePosition']; a = p[:]; m = (abs(a[:, 1]) < 0.1) & (a[:, 0] % 10 == 5); "
                   "a[m, 1] = 2.5; p[...] = a"))
    GTEST_SKIP() << "no h5py";
  const HrtfSet thin = HrtfSet::load(path, 5.0);
  std::remove(path.c_str());
  ASSERT_EQ(thin.measuredAzimuths().size(), 36u);
  const HrtfSet& full = kemar();
  const double fs = full.sampleRate();
  const size_t fft = 1024;
  // Relative squared error of a against b on DFT bins [lo, hi], worst ear.
  auto error = [&](const HrirPair& a, const HrirPair& b, size_t lo, size_t hi) {
    double worst = 0;
    for (int ear = 0; ear < 2; ++ear) {
      const auto& x = ear ? a.right : a.left;
      const auto& y = ear ? b.right : b.left;
      const auto X = realDft(x.data(), x.size(), fft), Y = realDft(y.data(), y.size(), fft);
      double err = 0, ref = 0;
      for (size_t k = lo; k <= hi; ++k) err += std::norm(X[k] - Y[k]), ref += std::norm(Y[k]);
      worst = std::max(worst, err / ref);
    }
    return worst;
  };
  const size_t band_lo = 12, band_hi = 34, high_lo = 35, high_hi = 186;  // 517-1464 Hz, 1.5-8 kHz
  double sum_interp = 0, sum_naive = 0;
  int better = 0;
  for (double deg = -175; deg < 180; deg += 10) {
    const HrirPair truth = full.at(deg2rad(deg));  // a measurement of the full ring
    const HrirPair interp = thin.at(deg2rad(deg));
    const HrirPair a = thin.at(deg2rad(deg - 5)), b = thin.at(deg2rad(deg + 5));
    HrirPair naive = a;
    for (size_t i = 0; i < naive.left.size(); ++i) {
      naive.left[i] = 0.5f * (a.left[i] + b.left[i]);
      naive.right[i] = 0.5f * (a.right[i] + b.right[i]);
    }
    EXPECT_NEAR((interp.delay_right - interp.delay_left) / fs, (truth.delay_right - truth.delay_left) / fs, 0.5 / fs)
        << deg;
    EXPECT_LT(error(interp, truth, band_lo, band_hi), 0.002) << deg;
    const double e_interp = error(interp, truth, high_lo, high_hi), e_naive = error(naive, truth, high_lo, high_hi);
    EXPECT_LT(e_interp, 2.0 * e_naive) << deg;
    sum_interp += e_interp;
    sum_naive += e_naive;
    better += e_interp < e_naive;
  }
  EXPECT_GE(better, 22);
  EXPECT_LT(sum_interp, 0.75 * sum_naive);
}

TEST(HrtfSetErrors, BadGridStep) { EXPECT_THROW(HrtfSet::load(kDefaultSofaPath, 7.0), std::invalid_argument); }

TEST(HrtfSet, ASetBuiltFromTheFilesRingIsTheLoadedSet) {
  // load() is readSofaRing() then fromRing(): a head a test builds goes the same way.
  const HrirRing ring = readSofaRing(kDefaultSofaPath);
  EXPECT_EQ(ring.azimuths.size(), 72u);
  EXPECT_NEAR(ring.range, 1.4, 1e-6);
  const HrtfSet built = HrtfSet::fromRing(ring, 1.0, "ring");
  const HrtfSet& h = kemar();
  ASSERT_EQ(built.size(), h.size());
  for (size_t i = 0; i < h.size(); i += 7) EXPECT_EQ(built.itd(i), h.itd(i)) << i;
  for (size_t m = 0; m < ring.azimuths.size(); ++m) EXPECT_EQ(h.measuredLeft(m), ring.left[m]) << m;
  EXPECT_EQ(h.measuredRange(), ring.range);
}

TEST(HrtfSet, ARingThatIsNoHeadIsRefusedByName) {
  HrirRing ring = readSofaRing(kDefaultSofaPath);
  ring.range = 0.0;
  try {
    HrtfSet::fromRing(ring, 1.0, "my head");
    FAIL() << "accepted a ring without a source distance";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("my head: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("source distance"), std::string::npos) << e.what();
  }
  ring = readSofaRing(kDefaultSofaPath);
  ring.left[3].pop_back();
  EXPECT_THROW(HrtfSet::fromRing(ring, 1.0, "short"), std::runtime_error);
}

}  // namespace
}  // namespace binloc
