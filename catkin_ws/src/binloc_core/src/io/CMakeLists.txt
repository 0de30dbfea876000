# io: WAV files (libsndfile), resampling (libsamplerate), typed YAML parameter reading (yaml-cpp):
# any settings struct's parameter table, and binloc's parameter file of the stages' settings.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(SAMPLERATE REQUIRED IMPORTED_TARGET samplerate)
find_package(yaml-cpp REQUIRED)

add_library(binloc_io wav.cpp resample.cpp yaml_params.cpp)
target_link_libraries(binloc_io PUBLIC PkgConfig::SNDFILE PkgConfig::SAMPLERATE yaml-cpp binloc_common)
# The parameter file needs the stages' tables: a library of its own, so that binloc_io (WAV,
# which the renderer uses) stays below the stages.
add_library(binloc_io_params pipeline_params.cpp)
target_link_libraries(binloc_io_params PUBLIC binloc_io binloc_likelihood binloc_filter binloc_control)

# The CLIs' one argument parser (binloc/io/cli.h: CLI11, header-only) and their --version,
# package.xml's (catkin reads it; the plain build in cmake/without_catkin.cmake).
find_package(CLI11 REQUIRED CONFIG)
add_library(binloc_cli INTERFACE)
target_link_libraries(binloc_cli INTERFACE CLI11::CLI11)
target_compile_definitions(binloc_cli INTERFACE BINLOC_VERSION="${binloc_core_VERSION}")

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_io
    ${PROJECT_SOURCE_DIR}/test/io/test_wav.cpp
    ${PROJECT_SOURCE_DIR}/test/io/test_resample.cpp
    ${PROJECT_SOURCE_DIR}/test/io/test_yaml_params.cpp
    ${PROJECT_SOURCE_DIR}/test/io/test_param_tables.cpp
    ${PROJECT_SOURCE_DIR}/test/io/test_pipeline_params.cpp)
  target_link_libraries(test_io binloc_io_params gtest_main)
  target_compile_definitions(test_io PRIVATE BINLOC_PARAMS_DOC="${PROJECT_SOURCE_DIR}/PARAMETERS.md")
endif()
