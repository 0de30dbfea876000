# control: stage 3, the information-based motion controller (seed paper section 3) and the
# command shaping (limits, keep-out, neck/base split).
add_library(binloc_control itd_model.cpp itd_fit.cpp predicted_variance.cpp command_shaping.cpp controller_params.cpp
  horizon_planner.cpp controller.cpp controller_params_yaml.cpp)
target_link_libraries(binloc_control PUBLIC binloc_common binloc_filter binloc_hrtf binloc_io Eigen3::Eigen)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_control
    ${PROJECT_SOURCE_DIR}/test/control/test_itd_model.cpp
    ${PROJECT_SOURCE_DIR}/test/control/test_predicted_variance.cpp
    ${PROJECT_SOURCE_DIR}/test/control/test_command_shaping.cpp
    ${PROJECT_SOURCE_DIR}/test/control/test_controller.cpp
    ${PROJECT_SOURCE_DIR}/test/control/test_controller_params_yaml.cpp)
  target_link_libraries(test_control binloc_control binloc_hrtf gtest_main)
  # Its own binary: it replaces the global operator new to count allocations.
  catkin_add_gtest(test_control_no_alloc ${PROJECT_SOURCE_DIR}/test/control/test_no_alloc.cpp)
  target_link_libraries(test_control_no_alloc binloc_control gtest_main)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(control_bench ${PROJECT_SOURCE_DIR}/bench/control_bench.cpp)
  target_link_libraries(control_bench binloc_control benchmark::benchmark)
endif()
