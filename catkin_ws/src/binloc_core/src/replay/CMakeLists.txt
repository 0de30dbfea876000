# replay: stage 1 + stage 2 offline over a recording and the head's trajectory, and the
# binloc_replay CLI (design.md section 6).
add_library(binloc_replay trajectory.cpp offline_pipeline.cpp)
target_link_libraries(binloc_replay PUBLIC binloc_pipeline binloc_filter binloc_likelihood binloc_hrtf binloc_common
  binloc_control)

# The CLI reads bags too (--bag): its bag_recording.cpp is the only ROS code here (rosbag, tf2).
# Without ROS it is built with bag_recording_without_ros.cpp, whose --bag names the ROS build.
if(BINLOC_ROS)
  add_executable(binloc_replay_cli ${PROJECT_SOURCE_DIR}/tools/binloc_replay/main.cpp
    ${PROJECT_SOURCE_DIR}/tools/binloc_replay/bag_recording.cpp)
  target_include_directories(binloc_replay_cli PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(binloc_replay_cli ${rosbag_LIBRARIES} ${tf2_LIBRARIES})
  add_dependencies(binloc_replay_cli ${catkin_EXPORTED_TARGETS})
else()
  add_executable(binloc_replay_cli ${PROJECT_SOURCE_DIR}/tools/binloc_replay/main.cpp
    ${PROJECT_SOURCE_DIR}/tools/binloc_replay/bag_recording_without_ros.cpp)
endif()
target_link_libraries(binloc_replay_cli binloc_replay binloc_io_params binloc_cli)
set_target_properties(binloc_replay_cli PROPERTIES OUTPUT_NAME binloc_replay
  RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/bin)
install(TARGETS binloc_replay_cli RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_replay
    ${PROJECT_SOURCE_DIR}/test/replay/test_trajectory.cpp
    ${PROJECT_SOURCE_DIR}/test/replay/test_offline_pipeline.cpp
    ${PROJECT_SOURCE_DIR}/test/replay/test_replay_cli.cpp)
  target_link_libraries(test_replay binloc_replay binloc_render binloc_io gtest_main)
  target_compile_definitions(test_replay PRIVATE BINLOC_REPLAY_EXE="$<TARGET_FILE:binloc_replay_cli>"
    BINLOC_REPLAY_READS_BAGS=$<BOOL:${BINLOC_ROS}>)
  add_dependencies(test_replay binloc_replay_cli)
  # bench/scenes (issue #18): the scene renderer is exact at measured directions, and binloc_replay
  # localises the paper condition it renders.
  catkin_add_nosetests(${PROJECT_SOURCE_DIR}/../../../bench/scenes/test_scenes.py DEPENDENCIES binloc_replay_cli)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(replay_bench ${PROJECT_SOURCE_DIR}/bench/replay_bench.cpp)
  target_link_libraries(replay_bench binloc_replay binloc_render binloc_io benchmark::benchmark)
  set_target_properties(replay_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/lib/binloc_core)
  target_compile_definitions(replay_bench PRIVATE BINLOC_REPLAY_EXE="$<TARGET_FILE:binloc_replay_cli>")
  add_dependencies(replay_bench binloc_replay_cli)
endif()
