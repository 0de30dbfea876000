# likelihood: stage-1 azimuth pseudo-likelihood and activity detection (FFTW3, Eigen).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(Boost REQUIRED)  # header-only Boost.Random: the null-law calibration's normals

add_library(binloc_likelihood azimuth_crb.cpp azimuth_estimator.cpp elevation_marginal.cpp gamma_law.cpp noise_model.cpp
  params.cpp stft_noise_law.cpp)
target_link_libraries(binloc_likelihood PUBLIC binloc_hrtf binloc_common Eigen3::Eigen PkgConfig::FFTW3 PRIVATE Boost::headers)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_likelihood
    ${PROJECT_SOURCE_DIR}/test/likelihood/test_gamma_law.cpp
    ${PROJECT_SOURCE_DIR}/test/likelihood/test_stft_noise_law.cpp
    ${PROJECT_SOURCE_DIR}/test/likelihood/test_azimuth_estimator.cpp
    ${PROJECT_SOURCE_DIR}/test/likelihood/test_noise_model.cpp
    ${PROJECT_SOURCE_DIR}/test/likelihood/test_sample_rates.cpp)
  target_link_libraries(test_likelihood binloc_likelihood binloc_render gtest_main)
  # Own executable: it replaces the global operator new to count allocations.
  catkin_add_gtest(test_likelihood_no_allocation ${PROJECT_SOURCE_DIR}/test/likelihood/test_likelihood_no_allocation.cpp)
  target_link_libraries(test_likelihood_no_allocation binloc_likelihood gtest_main)
endif()

# CLI: stage 1 on a WAV file, on PATH after sourcing the devel space.
add_executable(binloc_azimuth ${PROJECT_SOURCE_DIR}/tools/binloc_azimuth/main.cpp)
target_link_libraries(binloc_azimuth binloc_likelihood binloc_io binloc_hrtf binloc_cli)
set_target_properties(binloc_azimuth PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/bin)
install(TARGETS binloc_azimuth RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Runs the built CLI on rendered and malformed inputs.
  catkin_add_gtest(test_binloc_azimuth ${PROJECT_SOURCE_DIR}/test/likelihood/test_binloc_azimuth_cli.cpp)
  target_link_libraries(test_binloc_azimuth binloc_render binloc_io gtest_main)
  target_compile_definitions(test_binloc_azimuth PRIVATE BINLOC_AZIMUTH_EXE="$<TARGET_FILE:binloc_azimuth>")
  add_dependencies(test_binloc_azimuth binloc_azimuth)
endif()

# Benchmarks (Google Benchmark): time per window; and the CRB table (plain executable).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(likelihood_bench ${PROJECT_SOURCE_DIR}/bench/likelihood_bench.cpp)
  target_link_libraries(likelihood_bench binloc_likelihood binloc_render benchmark::benchmark)
endif()
