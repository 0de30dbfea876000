# filter: stage 2, the Gaussian-mixture square-root UKF over the head-to-source position.
# The filter depends on common only (its parameter table too; binloc_io reads it from YAML).
add_library(binloc_filter filter_params.cpp likelihood_mixture.cpp sqrt_ukf.cpp gm_sr_ukf.cpp reinit_evidence.cpp
  innovation_consistency.cpp)
target_link_libraries(binloc_filter PUBLIC binloc_common Eigen3::Eigen)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_filter
    ${PROJECT_SOURCE_DIR}/test/filter/test_sqrt_ukf.cpp
    ${PROJECT_SOURCE_DIR}/test/filter/test_likelihood_mixture.cpp
    ${PROJECT_SOURCE_DIR}/test/filter/test_gm_sr_ukf.cpp
    ${PROJECT_SOURCE_DIR}/test/filter/test_filter_params_yaml.cpp
    ${PROJECT_SOURCE_DIR}/test/filter/test_synthetic_scenes.cpp
    ${PROJECT_SOURCE_DIR}/test/filter/test_bad_numbers.cpp
    ${PROJECT_SOURCE_DIR}/test/filter/test_reinit_evidence.cpp
    ${PROJECT_SOURCE_DIR}/test/filter/test_model_mismatch.cpp)
  target_link_libraries(test_filter binloc_filter binloc_io gtest_main)
  # Its own binary: it replaces the global operator new to count allocations.
  catkin_add_gtest(test_filter_no_alloc ${PROJECT_SOURCE_DIR}/test/filter/test_no_alloc.cpp)
  target_link_libraries(test_filter_no_alloc binloc_filter gtest_main)
endif()

if(CATKIN_ENABLE_TESTING)
  # The filter on rendered scenes: stage 1's renderer and estimator make the measurements.
  catkin_add_gtest(test_filter_rendered ${PROJECT_SOURCE_DIR}/test/filter/test_rendered_scenes.cpp)
  target_link_libraries(test_filter_rendered binloc_filter binloc_likelihood binloc_render binloc_hrtf gtest_main)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(filter_bench ${PROJECT_SOURCE_DIR}/bench/filter_bench.cpp)
  target_link_libraries(filter_bench binloc_filter benchmark::benchmark)
  set_target_properties(filter_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/lib/binloc_core)
endif()
