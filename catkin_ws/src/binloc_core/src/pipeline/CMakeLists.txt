# pipeline: the one chain of stages (stage 1 -> likelihood mixture -> stage 2) that the
# component, the replay and the simulator all run, window by window.
add_library(binloc_pipeline stage_chain.cpp)
target_link_libraries(binloc_pipeline PUBLIC binloc_likelihood binloc_filter binloc_hrtf binloc_common)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_pipeline ${PROJECT_SOURCE_DIR}/test/pipeline/test_stage_chain.cpp)
  target_link_libraries(test_pipeline binloc_pipeline binloc_render gtest_main)
  # Its own binary: it replaces the global operator new to count allocations.
  catkin_add_gtest(test_pipeline_no_alloc ${PROJECT_SOURCE_DIR}/test/pipeline/test_no_alloc.cpp)
  target_link_libraries(test_pipeline_no_alloc binloc_pipeline binloc_render gtest_main)
endif()
