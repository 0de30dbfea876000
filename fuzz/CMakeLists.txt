# libFuzzer harnesses for every way data enters binloc (make fuzz). A plain CMake project built
# with clang, the fuzzer runtime, AddressSanitizer and UndefinedBehaviorSanitizer over the same
# library sources the catkin build compiles (the ROS shells are not fuzzed: they only
# translate messages into the calls fuzzed here).
cmake_minimum_required(VERSION 3.10)
project(binloc_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)

set(SANITIZE -fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
add_compile_options(${SANITIZE})
add_link_options(${SANITIZE})

set(WS ${CMAKE_CURRENT_SOURCE_DIR}/../catkin_ws/src)
find_package(Threads REQUIRED)

# The core's own plain-CMake build (the one `make test` checks without ROS), sanitised like
# the harnesses: its module libraries, built only as far as the harnesses need them.
set(BINLOC_ROS OFF CACHE BOOL "" FORCE)
set(CATKIN_ENABLE_TESTING OFF CACHE BOOL "" FORCE)
set(CMAKE_DISABLE_FIND_PACKAGE_benchmark ON)
add_subdirectory(${WS}/binloc_core core EXCLUDE_FROM_ALL)
add_library(fuzz_core INTERFACE)
target_link_libraries(fuzz_core INTERFACE binloc_io binloc_io_params binloc_hrtf binloc_likelihood binloc_replay binloc_sim
  binloc_component)
target_include_directories(fuzz_core INTERFACE ${WS}/binloc_core/include)

file(GLOB CAN_SOURCES CONFIGURE_DEPENDS ${WS}/binloc_drivers/src/can/bus/*.cpp ${WS}/binloc_drivers/src/can/canopen/*.cpp)
add_library(fuzz_can STATIC ${CAN_SOURCES})
target_include_directories(fuzz_can PUBLIC ${WS}/binloc_drivers/include ${WS}/binloc_core/include)  # binloc/rt/angles.h
target_link_libraries(fuzz_can PUBLIC Threads::Threads)

foreach(harness wav trajectory_csv yaml_params sofa audio_chunks)
  add_executable(fuzz_${harness} harness/fuzz_${harness}.cpp)
  target_compile_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${harness} fuzz_core)
endforeach()
add_executable(fuzz_can_master harness/fuzz_can_master.cpp)
target_compile_options(fuzz_can_master PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_can_master PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_can_master fuzz_can)
