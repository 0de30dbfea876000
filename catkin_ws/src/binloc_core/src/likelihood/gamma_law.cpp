#include "binloc/likelihood/gamma_law.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace binloc {
namespace {

// P(a, x) by its power series (converges fast for x < a + 1).
double lowerSeries(double a, double x) {
  double term = 1.0 / a, sum = term;
  for (int n = 1; n < 10000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * 1e-16) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Q(a, x) by Lentz's continued fraction (converges fast for x >= a + 1).
double upperFraction(double a, double x) {
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-16) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

}  // namespace

double gammaUpperTail(double shape, double x) {
  if (!(shape > 0.0)) throw std::invalid_argument("gammaUpperTail: shape must be positive");
  if (x <= 0.0) return 1.0;
  return x < shape + 1.0 ? 1.0 - lowerSeries(shape, x) : upperFraction(shape, x);
}

double gammaUpperQuantile(double shape, double p) {
  if (!(shape > 0.0) || !(p > 0.0 && p < 1.0))
    throw std::invalid_argument("gammaUpperQuantile: need shape > 0 and 0 < p < 1");
  // Wilson-Hilferty start: chi-square(2a)/2 is close to a * (1 - 1/(9a) + z sqrt(1/(9a)))^3.
  // z = upper-tail normal quantile by Acklam-free inversion of erfc with a few Newton steps.
  double z = 0.0;
  for (int i = 0; i < 60; ++i) {
    const double tail = 0.5 * std::erfc(z / std::sqrt(2.0));
    const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
    const double step = (tail - p) / pdf;
    z += std::max(-2.0, std::min(2.0, step));
    if (std::abs(step) < 1e-12) break;
  }
  const double v = 1.0 / (9.0 * shape);
  double x = std::max(shape * std::pow(std::max(1.0 - v + z * std::sqrt(v), 0.05), 3.0), 1e-10);
  // Safeguarded Newton on log Q(a, x) - log p (well scaled down to tiny tail probabilities).
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 200; ++i) {
    const double q = gammaUpperTail(shape, x);
    if (q > p)
      lo = x;
    else
      hi = x;
    const double log_pdf = -x + (shape - 1.0) * std::log(x) - std::lgamma(shape);
    const double g = std::log(q) - std::log(p);
    const double dg = -std::exp(log_pdf) / q;  // d log Q / dx
    double next = x - g / dg;
    if (!(next > lo && next < hi)) next = std::isfinite(hi) ? 0.5 * (lo + hi) : 2.0 * x;
    if (std::abs(next - x) <= 1e-13 * x) return next;
    x = next;
  }
  return x;
}

}  // namespace binloc
