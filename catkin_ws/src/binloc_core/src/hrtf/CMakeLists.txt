# hrtf: the horizontal ring of a SOFA file (libmysofa) on a fine azimuth grid, interpolated
# with the broadband delays separated (FFTW3).
find_package(PkgConfig REQUIRED)
pkg_check_modules(MYSOFA REQUIRED IMPORTED_TARGET libmysofa)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

add_library(binloc_hrtf hrtf_set.cpp sofa_rings.cpp broadband_delay.cpp real_dft.cpp)
target_link_libraries(binloc_hrtf PUBLIC binloc_common PRIVATE PkgConfig::MYSOFA PkgConfig::FFTW3)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_hrtf
    ${PROJECT_SOURCE_DIR}/test/hrtf/test_hrtf_set.cpp
    ${PROJECT_SOURCE_DIR}/test/hrtf/test_real_dft.cpp)
  target_link_libraries(test_hrtf binloc_hrtf binloc_io gtest_main)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(hrtf_bench ${PROJECT_SOURCE_DIR}/bench/hrtf_bench.cpp)
  target_link_libraries(hrtf_bench binloc_hrtf benchmark::benchmark)
endif()
