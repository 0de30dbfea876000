# rt: the one real-time toolkit of both packages, ROS-free, on libc and pthread only: the
# monotonic clock, the real-time set-up, the periodic executive and its deadline accounts, the
# lock-free hand-offs (SPSC ring, LatestValue), the monotonic wake-up, percentiles, angles.
find_package(Threads REQUIRED)
add_library(binloc_rt
  percentiles.cpp
  periodic_executive.cpp
  realtime.cpp
  wakeup.cpp)
target_link_libraries(binloc_rt PUBLIC Threads::Threads)

if(CATKIN_ENABLE_TESTING)
  set(rt_test_dir ${PROJECT_SOURCE_DIR}/test/rt)
  catkin_add_gtest(test_rt
    ${rt_test_dir}/test_angles.cpp
    ${rt_test_dir}/test_latest_value.cpp
    ${rt_test_dir}/test_percentiles.cpp
    ${rt_test_dir}/test_periodic_executive.cpp
    ${rt_test_dir}/test_realtime.cpp
    ${rt_test_dir}/test_spsc_ring.cpp
    ${rt_test_dir}/test_wakeup.cpp)
  target_link_libraries(test_rt binloc_rt gtest_main)
endif()
