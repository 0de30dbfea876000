# The proof that the build without ROS needs no ROS: no object of it read a header of a ROS
# package and no program links a ROS library (check_no_ros.py says why compiling is no proof).
# It traces files to Debian packages, so it runs where dpkg keeps its file lists.
if(EXISTS /var/lib/dpkg/info)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME build_reads_and_links_nothing_of_ros
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_no_ros.py --source-dir ${PROJECT_SOURCE_DIR}
      ${PROJECT_BINARY_DIR})
else()
  message(STATUS "no dpkg file lists: skipping the check that this build reads no ROS header")
endif()
