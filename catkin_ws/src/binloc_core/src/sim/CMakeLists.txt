# sim: the closed-loop offline simulator (renderer -> stage 1 -> filter -> controller ->
# neck and base kinematics) and its CLI binloc_sim (design.md section 6).
add_library(binloc_sim scenario.cpp kinematics.cpp simulator.cpp)
target_link_libraries(binloc_sim PUBLIC binloc_pipeline binloc_render binloc_likelihood binloc_filter binloc_control binloc_hrtf
  binloc_io binloc_common Eigen3::Eigen)
find_package(nlohmann_json REQUIRED CONFIG)  # the summary's JSON
target_link_libraries(binloc_sim PRIVATE nlohmann_json::nlohmann_json)

add_executable(binloc_sim_cli ${PROJECT_SOURCE_DIR}/tools/binloc_sim/main.cpp)
target_link_libraries(binloc_sim_cli binloc_sim binloc_cli)
set_target_properties(binloc_sim_cli PROPERTIES OUTPUT_NAME binloc_sim RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/bin)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_sim
    ${PROJECT_SOURCE_DIR}/test/sim/test_kinematics.cpp
    ${PROJECT_SOURCE_DIR}/test/sim/test_scenario.cpp
    ${PROJECT_SOURCE_DIR}/test/sim/test_simulator.cpp)
  target_link_libraries(test_sim binloc_sim nlohmann_json::nlohmann_json gtest_main)
  target_compile_definitions(test_sim PRIVATE BINLOC_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
  # binloc_eval.py: statistics on synthetic runs, and one small evaluation through binloc_sim.
  catkin_add_nosetests(${PROJECT_SOURCE_DIR}/test/sim/test_binloc_eval.py DEPENDENCIES binloc_sim_cli)
  # The three CLIs' command lines (here: the last of their modules).
  catkin_add_gtest(test_tools_cli ${PROJECT_SOURCE_DIR}/test/tools/test_tools_cli.cpp)
  target_link_libraries(test_tools_cli gtest_main)
  target_compile_definitions(test_tools_cli PRIVATE BINLOC_AZIMUTH_EXE="$<TARGET_FILE:binloc_azimuth>"
    BINLOC_REPLAY_EXE="$<TARGET_FILE:binloc_replay_cli>" BINLOC_SIM_EXE="$<TARGET_FILE:binloc_sim_cli>"
    BINLOC_PACKAGE_XML="${PROJECT_SOURCE_DIR}/package.xml")
  add_dependencies(test_tools_cli binloc_azimuth binloc_replay_cli binloc_sim_cli)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(sim_bench ${PROJECT_SOURCE_DIR}/bench/sim_bench.cpp)
  target_link_libraries(sim_bench binloc_sim benchmark::benchmark)
  target_compile_definitions(sim_bench PRIVATE BINLOC_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
endif()
