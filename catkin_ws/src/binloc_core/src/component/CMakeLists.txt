# component: the real-time GenoM3-style component binloc, ROS-free (ports, periodic tasks,
# activities and their codels, exceptions, attributes); the nodelet in ros/ only translates.
find_package(Threads REQUIRED)
add_library(binloc_component
  activity.cpp
  attributes.cpp
  audio_input.cpp
  component.cpp
  component_options.cpp
  diagnostics.cpp
  exception.cpp
  goal_book.cpp
  maths_pipeline.cpp
  outage_pause.cpp
  ports.cpp
  pose_history.cpp
  publish_timing.cpp
  track_port.cpp)
target_link_libraries(binloc_component PUBLIC binloc_rt binloc_common binloc_hrtf binloc_likelihood binloc_filter binloc_pipeline
  binloc_control Threads::Threads)

if(CATKIN_ENABLE_TESTING)
  set(component_test_dir ${PROJECT_SOURCE_DIR}/test/component)
  catkin_add_gtest(test_component
    ${component_test_dir}/test_activity.cpp
    ${component_test_dir}/test_attributes.cpp
    ${component_test_dir}/test_audio_input.cpp
    ${component_test_dir}/test_pose_history.cpp
    ${component_test_dir}/test_publish_timing.cpp
    ${component_test_dir}/test_component.cpp
    ${component_test_dir}/test_bad_numbers.cpp
    ${component_test_dir}/test_posterior_port.cpp
    ${component_test_dir}/test_component_options.cpp
    ${component_test_dir}/test_diagnostics.cpp
    ${component_test_dir}/test_goal_book.cpp
    ${component_test_dir}/test_outage_pause.cpp)
  target_link_libraries(test_component binloc_component gtest_main)
  # Its own binary: it replaces malloc and the global operator new to count allocations.
  catkin_add_gtest(test_component_no_alloc ${component_test_dir}/test_no_alloc.cpp)
  target_link_libraries(test_component_no_alloc binloc_component binloc_render gtest_main)
  # The component with the real stages on rendered audio holding NaN, Inf and silence.
  catkin_add_gtest(test_component_rendered ${component_test_dir}/test_bad_numbers_rendered.cpp)
  target_link_libraries(test_component_rendered binloc_component binloc_render gtest_main)
  # The component, the replay and the simulator's chain of stages agree window by window.
  catkin_add_gtest(test_front_ends_agree ${PROJECT_SOURCE_DIR}/test/pipeline/test_front_ends_agree.cpp)
  target_link_libraries(test_front_ends_agree binloc_component binloc_replay binloc_render gtest_main)
endif()
