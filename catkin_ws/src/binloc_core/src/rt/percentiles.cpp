#include "binloc/rt/percentiles.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace binloc {
namespace rt {

double percentile(double* first, double* last, double q) {
  const std::size_t n = static_cast<std::size_t>(last - first);
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  const double clamped = std::min(1.0, std::max(0.0, q));
  // 1-based rank ceil(q n), at least 1; as an index: rank - 1.
  const auto rank = static_cast<std::size_t>(std::ceil(clamped * static_cast<double>(n)));
  const std::size_t index = std::min(n - 1, rank > 0 ? rank - 1 : 0);
  std::nth_element(first, first + index, last);
  return first[index];
}

double percentile(std::vector<double> samples, double q) {
  return percentile(samples.data(), samples.data() + samples.size(), q);
}

RollingPercentiles::RollingPercentiles(std::size_t capacity) : samples_(capacity), scratch_(capacity) {}

void RollingPercentiles::add(double value) {
  samples_[next_] = value;
  next_ = (next_ + 1) % samples_.size();
  count_ = std::min(count_ + 1, samples_.size());
}

double RollingPercentiles::percentile(double q) {
  std::copy(samples_.begin(), samples_.begin() + static_cast<std::ptrdiff_t>(count_), scratch_.begin());
  return rt::percentile(scratch_.data(), scratch_.data() + count_, q);
}

}  // namespace rt
}  // namespace binloc
