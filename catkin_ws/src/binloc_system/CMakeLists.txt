# binloc_system: the launch files (the repository's top-level launch/, this package's through the
# launch symlink: roslaunch binloc_system sim.launch), the nodes and tools they and `make demo` use (scripts/, and
# iso_itd_markers, drawn with the component's own ITD model), a small Python package for reading binloc bags and scoring an
# estimate against the simulator's ground truth (src/binloc_system), and it registers the system
# rostests whose .test files live in the repository's top-level test/ folder, next to the launch
# files (launch/) and bag fixtures (rosbag_fixtures/) they exercise; their checker nodes are in
# test/ here, where rostest finds them by package.
cmake_minimum_required(VERSION 3.0.2)
project(binloc_system)
find_package(catkin REQUIRED COMPONENTS roscpp visualization_msgs binloc_core)
find_package(Eigen3 REQUIRED)
catkin_python_setup()
catkin_package(CATKIN_DEPENDS roscpp visualization_msgs binloc_core)

add_executable(iso_itd_markers src/iso_itd/iso_itd_markers.cpp)
target_include_directories(iso_itd_markers PRIVATE ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})
target_link_libraries(iso_itd_markers ${catkin_LIBRARIES})
add_dependencies(iso_itd_markers ${catkin_EXPORTED_TARGETS})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  get_filename_component(system_test_dir ${PROJECT_SOURCE_DIR}/../../../test ABSOLUTE)
  # add_rostest() names a test after its path relative to this package, which for a file outside
  # it would be the clone's absolute path; the same rostest command, registered under the file's
  # own name (results: rostest-system_<name>.xml).
  catkin_add_nosetests(test/test_binloc_plot.py)
  catkin_add_nosetests(test/test_soak_analysis.py)
  catkin_add_nosetests(test/test_bag_migration.py)
  catkin_add_nosetests(test/test_network_exposure.py)
  catkin_add_nosetests(test/test_binloc_replay_bag.py)
  foreach(t closed_loop robot_launch bag_static bag_rotation bag_info_gradient rviz_inspect respawn)
    catkin_run_tests_target("rostest" system_${t}.test "rostest-system_${t}.xml"
      COMMAND "${PYTHON_EXECUTABLE} /usr/bin/rostest --pkgdir=${PROJECT_SOURCE_DIR} --package=${PROJECT_NAME} \
--results-filename system_${t}.xml --results-base-dir \"${CATKIN_TEST_RESULTS_DIR}\" ${system_test_dir}/${t}.test")
  endforeach()
endif()

# Install space: the nodes and tools, the Python package (catkin_python_setup), and the launch
# files with their rviz configuration (launch/ is the repository's top-level launch/).
install(TARGETS iso_itd_markers RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/binloc_plot.py scripts/localize.py scripts/robot_tf.py scripts/soak.py
  scripts/truth_markers.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES scripts/soak_faults.py scripts/soak_monitor.py scripts/soak_operator.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(PROGRAMS scripts/fifo_or_normal.sh DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# launch is a symlink, which install(DIRECTORY) would copy as a link: its target's files.
file(GLOB launch_files ${PROJECT_SOURCE_DIR}/launch/*)
install(FILES ${launch_files} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/launch)
