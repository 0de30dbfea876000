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
          .real("elevation_min_deg", &P::elevation_min_deg, closed(-90.0, 0.0), "deg",
                "lowest source elevation the likelihood allows (marginalised over the range)")
          .real("elevation_max_deg", &P::elevation_max_deg, closed(0.0, 90.0), "deg",
                "highest source elevation the likelihood allows")
          .real("elevation_step_deg", &P::elevation_step_deg, above(0.0), "deg",
                "spacing of the HRTF rings loaded in the elevation range")
          .real("false_alarm_rate", &P::false_alarm_rate, open(0.0, 1.0), "",
                "probability that a noise-only window is declared active")
          .real("noise_adaptation", &P::noise_adaptation, openClosed(0.0, 1.0), "",
                "forgetting factor of the noise variance per inactive window")
          .real("initial_noise_variance", &P::initial_noise_variance, anyFinite(), "",
                "initial noise variance per ear (float samples squared); <= 0: estimated from the first window")
          .real("noise_shape_adaptation", &P::noise_shape_adaptation, closed(0.0, 1.0), "",
                "forgetting factor of the noise's interaural cross-spectrum per noise-only window; 0: white noise")
          .real("noise_max_coherence", &P::noise_max_coherence, closedOpen(0.0, 1.0), "",
                "upper bound of the learnt interaural coherence of the noise")
          .real("noise_learning_s", &P::noise_learning_s, atLeast(0.0), "s",
                "start-up time whose windows are noise by declaration (listen to the room first)")
          .real("noise_relearn_ratio", &P::noise_relearn_ratio, above(1.0), "",
                "residual over its noise-model prediction above which the noise level is re-learnt")
          .real("noise_change_threshold", &P::noise_change_threshold, above(0.0), "",
                "CUSUM threshold of the change detector on noise-only windows (shape re-learnt)")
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

std::vector<double> LikelihoodParams::elevationsDeg() const {
  std::vector<double> out;
  for (int i = 0; elevation_min_deg + i * elevation_step_deg <= elevation_max_deg + 1e-9; ++i)
    out.push_back(elevation_min_deg + i * elevation_step_deg);
  return out;
}

std::string LikelihoodParams::validate() const { return table().validate(*this); }

}  // namespace binloc
