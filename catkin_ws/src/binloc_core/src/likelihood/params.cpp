#include "binloc/likelihood/params.h"

namespace binloc {

const ParamTable<LikelihoodParams>& LikelihoodParams::table() {
  using P = LikelihoodParams;
  static const ParamTable<P> t =
      ParamTable<P>("likelihood")
          .real("window_s", &P::window_s, above(0.0), "s", "analysis window: one likelihood per window")
          .real("frame_s", &P::frame_s, above(0.0), "s", "STFT frame length, rounded to samples at the audio rate")
          .real("hop_s", &P::hop_s, above(0.0), "s", "STFT hop, at most frame_s, rounded to samples at the audio rate")
          .boolean("interaural_alignment", &P::interaural_alignment,
                   "realign the ears' frames by a first-pass ITD before the final likelihood")
          .choice("window", &P::window, {{"hann", StftWindow::kHann}, {"rectangular", StftWindow::kRectangular}},
                  "STFT window")
          .real("band_low_hz", &P::band_low_hz, atLeast(0.0), "Hz", "analysis band, lower edge")
          .real("band_high_hz", &P::band_high_hz, above(0.0), "Hz", "analysis band, upper edge")
          .real("max_clipped_fraction", &P::max_clipped_fraction, closed(0.0, 1.0), "",
                "largest fraction of a window's samples at full scale; a window with more is refused")
          .real("false_alarm_rate", &P::false_alarm_rate, open(0.0, 1.0), "",
                "probability that a noise-only window is declared active")
          .real("noise_adaptation", &P::noise_adaptation, openClosed(0.0, 1.0), "",
                "forgetting factor of the noise variance per inactive window")
          .real("initial_noise_variance", &P::initial_noise_variance, anyFinite(), "",
                "initial noise variance per ear (float samples squared); <= 0: estimated from the first window")
          .integer("max_peaks", &P::max_peaks, atLeast(1), "", "likelihood peaks reported (front/back needs 2)")
          .integer("calibration_windows", &P::calibration_windows, atLeast(100), "",
                   "noise-only windows simulated to calibrate the detector's null law")
          .integer("calibration_seed", &P::calibration_seed, anyFinite(), "", "seed of that calibration")
          .check([](const P& p) {
            return p.hop_s <= p.frame_s ? std::string()
                                        : "hop_s (" + formatNumber(p.hop_s) + " s) must be at most frame_s (" +
                                              formatNumber(p.frame_s) + " s)";
          })
          .check([](const P& p) {
            return p.band_high_hz > p.band_low_hz ? std::string()
                                                  : "need band_low_hz < band_high_hz: raise band_high_hz above " +
                                                        formatNumber(p.band_low_hz) + " Hz";
          });
  return t;
}

std::string LikelihoodParams::validate() const { return table().validate(*this); }

}  // namespace binloc
