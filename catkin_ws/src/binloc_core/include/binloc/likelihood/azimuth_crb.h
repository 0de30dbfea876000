#pragma once
// Cramer-Rao bound of the azimuth from one analysis window, for tests and benchmarks of stage 1.
//
// The two ears' signals are a zero-mean stationary Gaussian process: a source of one-sided
// spectral density s(f) through the HRTF pair h(theta, f) = (H_L, H_R), plus independent white
// noise of one-sided density n per ear, so the 2 x 2 spectral matrix is
// Sigma(f) = s(f) h h^H + n I. Over a window of duration T the Fourier coefficients of the band
// are ~T df independent complex Gaussian vectors per df, and the Fisher information of theta is
// Whittle's
//   J(theta) = T integral_band tr(Sigma^-1 dSigma/dtheta Sigma^-1 dSigma/dtheta) df,
// with dh/dtheta from the HRTF grid (central difference). It uses every cue the likelihood
// uses (interaural delay, level and the spectral detail of the ITF), unlike the delay-only
// bound of Knapp and Carter; near the interaural axis, where the delay stops changing with
// azimuth, it stays finite.
#include <functional>

#include "binloc/hrtf/hrtf_set.h"

namespace binloc {

/// Standard-deviation bound (rad) of an unbiased azimuth estimate at the grid direction nearest
/// `azimuth_rad`; `source_psd(f)` is the source's one-sided density at the ears' reference
/// (already divided by the squared distance), `noise_psd` the noise's (2 s_n^2 / fs).
double azimuthCrb(const HrtfSet& hrtf, double azimuth_rad, const std::function<double(double)>& source_psd,
                  double noise_psd, double duration_s, double band_low_hz, double band_high_hz);

}  // namespace binloc
