#pragma once
// Broadband (onset) delay of an impulse response, used to interpolate HRIRs without smearing
// the interaural delay.
//
// Method: minimum-phase cross-correlation (MPXC; Nam, Abel & Smith 2008; compared with the
// other ITD estimators by Katz & Noisternig, JASA 2014, and found robust). An HRIR is close
// to its minimum-phase version delayed by a pure (broadband) delay plus a small all-pass
// remainder; the lag of the maximum cross-correlation between h and its minimum-phase
// version h_min (built from the real cepstrum of |H|) is that delay. Unlike a threshold onset
// detector it uses the whole response, so it is not thrown off by the low-passed, weak
// contralateral onset, and it is fractional (8x band-limited upsampling of the
// cross-correlation and a parabolic fit of its peak).
// The cross-correlation is restricted to frequencies below `max_frequency_hz`: for the KEMAR
// ring the full-band estimate jumps by 3 to 5 samples between neighbouring measurements
// (ipsilateral near 15 deg, contralateral near 100 deg, where the high-frequency response has no
// single delay), while below 1.5 kHz, where interaural phase is unambiguous (duplex theory) and
// where stage 1 looks, it is smooth all round the head.
#include <complex>
#include <cstddef>
#include <vector>

namespace binloc {

/// Default upper frequency of the delay estimate, Hz.
constexpr double kDelayBandHz = 1500.0;

/// Broadband delay of h[0..n), in samples (fractional, >= 0), estimated from the
/// cross-spectrum of h and its minimum-phase version below max_frequency_hz.
double broadbandDelay(const float* h, size_t n, double sample_rate, double max_frequency_hz = kDelayBandHz);

}  // namespace binloc
