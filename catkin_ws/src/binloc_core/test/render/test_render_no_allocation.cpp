#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "binloc/render/binaural_renderer.h"

namespace binloc {
namespace {

// The fake audio device calls render() from its real-time thread: no heap allocation, static
// or moving source, whatever the call length.
TEST(BinauralRenderer, RenderDoesNotAllocate) {
  const HrtfSet hrtf = HrtfSet::load();
  const double fs = hrtf.sampleRate();
  BinauralRenderer r(hrtf, fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 1));
  std::vector<float> out(2 * 2205);
  r.render({1.0, 0.0}, {1.0, 0.0}, out.data(), 2205);  // first call primes the delay line
  {                                                    // the counter sees allocations (else this test could not fail)
    const long start = binloc_test::g_allocations.load();
    std::vector<float> probe(16);
    EXPECT_GT(binloc_test::g_allocations.load(), start);
  }
  const long before = binloc_test::g_allocations.load();
  for (int i = 0; i < 10; ++i) r.render({1.0, 0.1 * i}, {1.0, 0.1 * (i + 1)}, out.data(), 100 + 200 * i);
  EXPECT_EQ(binloc_test::g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace binloc
