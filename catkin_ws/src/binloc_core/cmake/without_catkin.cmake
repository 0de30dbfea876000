# The plain CMake build (BINLOC_ROS=OFF): the few catkin names the per-module CMakeLists use,
# given their plain meaning, so that src/<module>/CMakeLists.txt is one description for both
# builds. The layout is a catkin devel space's: CLIs in devel/bin, tests in devel/lib/binloc_core.
set(CATKIN_DEVEL_PREFIX ${PROJECT_BINARY_DIR}/devel)
#catkin_lint: ignore_once immutable_var (this is the build without catkin, which defines none of it)
set(CATKIN_GLOBAL_BIN_DESTINATION bin)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME})
# The package's version, read from package.xml as catkin_package() reads it.
file(STRINGS ${PROJECT_SOURCE_DIR}/package.xml BINLOC_VERSION_LINE REGEX "<version>")
string(REGEX REPLACE ".*<version>([^<]*)</version>.*" "\\1" ${PROJECT_NAME}_VERSION "${BINLOC_VERSION_LINE}")

option(CATKIN_ENABLE_TESTING "the gtests (Debian's googletest), run by ctest" ON)
if(CATKIN_ENABLE_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  # The tests link googletest's main() by the name catkin's googletest build gives it.
  add_library(gtest_main INTERFACE)
  target_link_libraries(gtest_main INTERFACE GTest::gtest_main)
endif()

# catkin_add_gtest(target sources... [WORKING_DIRECTORY dir]): a googletest executable run by
# ctest, built with the rest (catkin builds it for run_tests only).
function(catkin_add_gtest target)
  cmake_parse_arguments(ARG "" "WORKING_DIRECTORY" "" ${ARGN})
  add_executable(${target} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${target} GTest::gtest)
  if(NOT ARG_WORKING_DIRECTORY)
    set(ARG_WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  add_test(NAME ${target} COMMAND ${target} WORKING_DIRECTORY ${ARG_WORKING_DIRECTORY})
endfunction()

# The Python tests run in catkin's devel space (rospy, binloc_msgs): skipped here.
function(catkin_add_nosetests path)
  message(STATUS "without catkin: skipping the Python test ${path}")
endfunction()
