# common: planar rigid motions, joints, parameter tables and Gaussian mixtures shared by every stage.
add_library(binloc_common gaussian_mixture.cpp joints.cpp param_table.cpp probability_ellipse.cpp)
target_link_libraries(binloc_common PUBLIC binloc_rt Eigen3::Eigen)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_common
    ${PROJECT_SOURCE_DIR}/test/common/test_pose2.cpp
    ${PROJECT_SOURCE_DIR}/test/common/test_gaussian_mixture.cpp
    ${PROJECT_SOURCE_DIR}/test/common/test_joints.cpp
    ${PROJECT_SOURCE_DIR}/test/common/test_param_table.cpp
    ${PROJECT_SOURCE_DIR}/test/common/test_probability_ellipse.cpp)
  target_link_libraries(test_common binloc_common gtest_main)
endif()
