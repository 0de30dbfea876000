#include "binloc/filter/likelihood_mixture.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "binloc/rt/angles.h"

namespace binloc {

bool LikelihoodMixture::add(const LikelihoodComponent& c) {
  if (count >= kCapacity) return false;
  components[count++] = c;
  return true;
}

const ParamTable<LikelihoodMixtureParams>& LikelihoodMixtureParams::table() {
  using P = LikelihoodMixtureParams;
  static const ParamTable<P> t =
      ParamTable<P>("likelihood_mixture")
          .integer("max_components", &P::max_components, closed(1, LikelihoodMixture::kCapacity), "",
                   "likelihood peaks kept as mixture components")
          .real("temperature", &P::temperature, above(0.0), "", "the log-likelihood is divided by this before fitting")
          .real("min_sigma", &P::min_sigma, above(0.0), "rad", "width floor of a component")
          .real("max_sigma", &P::max_sigma, above(0.0), "rad", "wider peaks are clamped to this")
          .real("min_relative_mass", &P::min_relative_mass, closedOpen(0.0, 1.0), "",
                "peaks lighter than this times the largest are dropped")
          .real("pinna_trust", &P::pinna_trust, closed(0.0, 1.0), "",
                "share of the likelihood's front/back contrast the filter believes")
          .real("mirror_tolerance", &P::mirror_tolerance, closedOpen(0.0, 0.5 * kPi), "rad",
                "a peak this close to another's mirror is its mirror-side peak")
          .check([](const P& p) {
            return p.max_sigma >= p.min_sigma ? std::string() : "need min_sigma <= max_sigma: raise max_sigma";
          });
  return t;
}

std::string LikelihoodMixtureParams::validate() const { return table().validate(*this); }

namespace {

struct Peak {
  double mean, sigma, log_mass;
};

// Parabola L(x0 + t) = l0 + p t + q t^2 through the grid point and its two neighbours at
// offsets a < 0 < b (the grid need not be uniform).
bool fitPeak(double x0, double a, double b, double lm, double l0, double lp, double max_sigma, Peak& peak) {
  const double da = lm - l0, db = lp - l0;
  const double q = (db / b - da / a) / (b - a);
  if (!(q < 0.0)) return false;  // flat or not a maximum: no curvature, no information
  const double p = da / a - q * a;
  const double t = std::clamp(-p / (2.0 * q), a, b);
  const double sigma = std::min(std::sqrt(-1.0 / (2.0 * q)), max_sigma);  // L'' = 2q = -1/sigma^2
  peak.mean = wrapAngle(x0 + t);
  peak.sigma = sigma;
  // Laplace approximation of the peak's mass, in logs: exp(L_peak) sqrt(2 pi) sigma.
  peak.log_mass = l0 + p * t + q * t * t + std::log(sigma);
  return true;
}

// Linear interpolation of the log-likelihood at an azimuth (-inf outside an open grid).
double logLikelihoodAt(const std::vector<double>& azimuth, const std::vector<double>& ll, bool circular, double theta) {
  const int n = static_cast<int>(azimuth.size());
  const double step = azimuth[1] - azimuth[0];
  double u = (circular ? wrapAngle(theta - azimuth[0]) : theta - azimuth[0]) / step;
  if (circular && u < 0.0) u += n;
  if (u < 0.0 || u > n - 1 + (circular ? 1 : 0)) return -std::numeric_limits<double>::infinity();
  const int i = std::min(static_cast<int>(u), n - 1);
  const double a = u - i;
  return (1.0 - a) * ll[i] + a * ll[(i + 1) % n];
}

}  // namespace

void approximateLikelihood(const std::vector<double>& azimuth, const std::vector<double>& log_likelihood,
                           const LikelihoodMixtureParams& params, LikelihoodMixture* out) {
  constexpr int kCap = LikelihoodMixture::kCapacity;
  out->clear();
  const int n = static_cast<int>(azimuth.size());
  if (n < 3 || static_cast<int>(log_likelihood.size()) != n) return;
  const double step = azimuth[1] - azimuth[0];
  const bool circular = std::abs(azimuth[n - 1] + step - azimuth[0] - 2.0 * kPi) < 0.5 * std::abs(step);
  const double inv_t = 1.0 / params.temperature;
  for (double l : log_likelihood) out->invalid_points += std::isnan(l) || l == std::numeric_limits<double>::infinity();

  // The heaviest peaks, sorted by decreasing mass, in a fixed array (no allocation).
  std::array<Peak, kCap> best{};
  int found = 0;
  for (int i = circular ? 0 : 1; i < (circular ? n : n - 1); ++i) {
    const int im = (i + n - 1) % n, ip = (i + 1) % n;
    const double l0 = log_likelihood[i], lm = log_likelihood[im], lp = log_likelihood[ip];
    if (!std::isfinite(l0) || !std::isfinite(lm) || !std::isfinite(lp)) continue;  // no parabola through them
    if (!(l0 >= lm && l0 > lp)) continue;  // ">=" on one side counts a two-point plateau once
    Peak peak;
    if (!fitPeak(azimuth[i], angleDiff(azimuth[im], azimuth[i]), angleDiff(azimuth[ip], azimuth[i]), lm * inv_t,
                 l0 * inv_t, lp * inv_t, params.max_sigma, peak))
      continue;
    int pos = found;
    while (pos > 0 && best[pos - 1].log_mass < peak.log_mass) --pos;
    if (pos >= kCap) continue;
    for (int k = std::min(found, kCap - 1); k > pos; --k) best[k] = best[k - 1];
    best[pos] = peak;
    found = std::min(found + 1, kCap);
  }
  if (found == 0) return;

  // Components in order of mass; with pinna_trust < 1 every peak comes with its front/back
  // mirror, the pair's mass contrast (from the matching peak, or from the likelihood at the
  // mirrored azimuth when it has no peak there) scaled by pinna_trust in the log domain.
  std::array<Peak, kCap> comp{};
  int count = 0;
  const int keep = std::min(params.max_components, kCap);
  std::array<bool, kCap> used{};
  const bool pair = params.pinna_trust < 1.0;
  for (int k = 0; k < found && count < keep; ++k) {
    if (used[k]) continue;
    used[k] = true;
    const Peak& major = best[k];
    const double mirror = frontBackMirror(major.mean);
    if (!pair || std::abs(angleDiff(major.mean, mirror)) < params.mirror_tolerance) {
      comp[count++] = major;  // no pairing, or a lateral peak that is its own mirror
      continue;
    }
    if (count + 2 > keep) break;
    int partner = -1;
    for (int m = k + 1; m < found; ++m)
      if (!used[m] && std::abs(angleDiff(best[m].mean, mirror)) < params.mirror_tolerance &&
          (partner < 0 || std::abs(angleDiff(best[m].mean, mirror)) < std::abs(angleDiff(best[partner].mean, mirror))))
        partner = m;
    // The minor side is the interaural mirror of the major peak: same width, the exact mirrored
    // azimuth (its own peak, if any, is displaced by the pinna and by the head's slight
    // front/back asymmetry, and would leak pinna evidence through its position).
    double minor_log_mass = logLikelihoodAt(azimuth, log_likelihood, circular, mirror) * inv_t + std::log(major.sigma);
    if (partner >= 0) {
      used[partner] = true;
      minor_log_mass = best[partner].log_mass;
    }
    Peak minor{mirror, major.sigma,
               params.pinna_trust == 0.0 ? major.log_mass
                                         : major.log_mass + params.pinna_trust * (minor_log_mass - major.log_mass)};
    comp[count++] = major;
    if (std::isfinite(minor.log_mass)) comp[count++] = minor;
  }

  double total = 0.0;
  for (int k = 0; k < count; ++k) {
    const double rel = std::exp(comp[k].log_mass - best[0].log_mass);
    if (!(rel >= params.min_relative_mass)) continue;
    total += rel;
    out->add({comp[k].mean, std::max(comp[k].sigma, params.min_sigma), rel});
  }
  for (int k = 0; k < out->count; ++k) out->components[k].weight /= total;
}

}  // namespace binloc
