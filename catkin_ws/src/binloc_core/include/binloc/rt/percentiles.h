#pragma once
// Percentiles of measured latencies and jitters, one definition for the diagnostics, the timing
// logs and the benchmarks of both packages: the nearest rank, i.e. the q-quantile is the
// smallest sample that at least a fraction q of the samples do not exceed (rank ceil(q n) of n
// sorted samples, the smallest for q = 0). It is always one of the samples, never interpolated.
#include <cstddef>
#include <vector>

namespace binloc {
namespace rt {

/// The q-quantile (q in [0, 1], clamped) of [first, last), which it reorders; NaN when empty.
double percentile(double* first, double* last, double q);
/// The same of a copy of `samples`.
double percentile(std::vector<double> samples, double q);

/// The last `capacity` samples of a measurement and their percentiles. Both buffers are
/// allocated by the constructor: add() and percentile() never allocate.
class RollingPercentiles {
 public:
  explicit RollingPercentiles(std::size_t capacity);
  void add(double value);
  std::size_t count() const { return count_; }
  /// The q-quantile of the samples kept; NaN when there are none.
  double percentile(double q);

 private:
  std::vector<double> samples_, scratch_;
  std::size_t next_ = 0, count_ = 0;
};

}  // namespace rt
}  // namespace binloc
