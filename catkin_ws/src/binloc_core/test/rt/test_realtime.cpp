// The real-time set-up: granted requests are reported as such, refused ones with reason and remedy.
#include <gtest/gtest.h>

#include <pthread.h>
#include <sched.h>

#include <thread>

#include "binloc/rt/realtime.h"

using namespace binloc::rt;

TEST(Realtime, RefusedRequestsAreReportedWithTheRemedyNotFatal) {
  RealtimeOptions rt;
  rt.fifo_priority = 0;
  rt.lock_memory = false;
  rt.cpu = 1000;  // no such CPU here
  const RealtimeStatus status = applyRealtime(rt);
  EXPECT_FALSE(status.fifo);
  EXPECT_EQ(status.cpu, -1);
  EXPECT_NE(status.warnings.find("pinning to CPU 1000 refused"), std::string::npos) << status.warnings;
  EXPECT_NE(status.warnings.find("online CPUs"), std::string::npos) << status.warnings;
  EXPECT_EQ(status.granted(), "SCHED_OTHER");
}

TEST(Realtime, NothingAskedNothingWarned) {
  RealtimeOptions rt;
  rt.fifo_priority = 0;
  rt.lock_memory = false;
  const RealtimeStatus status = applyRealtime(rt);
  EXPECT_EQ(status.warnings, "");
  EXPECT_FALSE(status.memory_locked);
}

TEST(Realtime, SchedFifoIsEitherGrantedOrExplained) {
  std::thread t([] {
    RealtimeOptions rt;
    rt.fifo_priority = 10;
    rt.lock_memory = false;
    cpu_set_t allowed;
    pthread_getaffinity_np(pthread_self(), sizeof(allowed), &allowed);
    rt.cpu = 0;
    while (!CPU_ISSET(rt.cpu, &allowed)) ++rt.cpu;  // the first CPU this process may use
    const RealtimeStatus status = applyRealtime(rt);
    int policy = 0;
    sched_param param{};
    pthread_getschedparam(pthread_self(), &policy, &param);
    if (status.fifo) {
      // What the status says is what the thread has.
      EXPECT_EQ(policy, SCHED_FIFO);
      EXPECT_EQ(param.sched_priority, 10);
      EXPECT_EQ(status.priority, 10);
      EXPECT_EQ(status.granted().rfind("SCHED_FIFO 10", 0), 0u) << status.granted();
    } else {
      EXPECT_NE(policy, SCHED_FIFO);
      EXPECT_NE(status.warnings.find("SCHED_FIFO priority 10 refused"), std::string::npos) << status.warnings;
      EXPECT_NE(status.warnings.find("rtprio"), std::string::npos) << status.warnings;
    }
    EXPECT_EQ(status.cpu, rt.cpu);
    EXPECT_NE(status.granted().find("on CPU " + std::to_string(rt.cpu)), std::string::npos) << status.granted();
  });
  t.join();
}
