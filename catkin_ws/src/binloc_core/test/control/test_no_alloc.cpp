// The control step runs in the real-time control task: after construction it must not touch
// the heap, for any strategy. This binary counts the calls of the global operator new.
#include <gtest/gtest.h>

#include "binloc/control/controller.h"
#include "../common/count_operator_new.h"

using namespace binloc;

TEST(ControlNoAlloc, StepDoesNotAllocate) {
  Mixture posterior;
  for (int i = 0; i < 12; ++i) {
    Hypothesis h;
    h.weight = 1.0 + i;
    h.gaussian.mean = {0.8 + 0.3 * i, (i % 2 ? 1.0 : -1.0) * 0.5};
    h.gaussian.cov << 0.1, 0.02, 0.02, 0.05;
    posterior.push_back(h);
  }
  for (const char* name : {"static", "rotation", "circular", "info_gradient", "info_horizon"}) {
    ControllerParams p;
    p.strategy = name;
    Controller c(p, ItdModel());
    JointArray joints;
    joints.add("neck_joint");
    c.step(posterior, joints);  // warm-up outside the count
    const long before = binloc_test::operator_new_calls.load();
    for (int k = 0; k < 20; ++k) joints.position[0] += 0.1 * c.step(posterior, joints).joints.velocity[0];
    EXPECT_EQ(binloc_test::operator_new_calls.load() - before, 0) << name;
  }
}
