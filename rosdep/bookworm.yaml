# The rosdep keys that binloc's package.xml files use (and may use: cli11, nlohmann-json-dev,
# dynamic_reconfigure, robot_state_publisher, python3-tqdm), resolved for Debian 12 (bookworm), where
# rosdep cannot reach its index: scripts/check_dependencies.py checks with it that
# debian-packages.txt installs exactly what the package.xml files declare. System and Python keys
# are upstream's (ros/rosdistro rosdep/base.yaml and python.yaml, their `debian` entries); ROS
# packages are named as Debian packages them (the C++ and the Python halves); binloc's own keys
# are in binloc.yaml. A new key: add it here (and to binloc.yaml when upstream lacks it).
# ROS packages
actionlib: [libactionlib-dev, python3-actionlib]
actionlib_msgs: [libactionlib-msgs-dev, python3-actionlib-msgs]
catkin: [catkin]
diagnostic_msgs: [libdiagnostic-msgs-dev, python3-diagnostic-msgs]
diagnostic_updater: [libdiagnostic-updater-dev]
dynamic_reconfigure: [libdynamic-reconfigure-config-init-mutex-dev, python3-dynamic-reconfigure]
genpy: [python3-genpy]
geometry_msgs: [libgeometry-msgs-dev, python3-geometry-msgs]
message_generation: [ros-message-generation]
message_runtime: [ros-message-runtime]
nodelet: [libnodeletlib-dev, libnodeletlib-tools]
pluginlib: [pluginlib-dev]
rosbag: [librosbag-dev, python3-rosbag]
roscpp: [libroscpp-dev]
rosgraph: [python3-rosgraph]
rosgraph_msgs: [libros-rosgraph-msgs-dev, python3-rosgraph-msgs]
roslaunch: [python3-roslaunch]
roslib: [python3-roslib]
rostopic: [python3-rostopic]
rospy: [python3-rospy]
rostest: [python3-rostest]
rosunit: [python3-rosunit]
robot_state_publisher: [ros-robot-state-publisher]
rviz: [rviz]
sensor_msgs: [libsensor-msgs-dev, python3-sensor-msgs]
std_msgs: [libstd-msgs-dev, python3-std-msgs]
std_srvs: [libstd-srvs-dev, python3-std-srvs]
tf2: [libtf2-dev]
tf2_msgs: [libtf2-msgs-dev, python3-tf2-msgs]
# tf2-tools: the static_transform_publisher and buffer_server nodes of tf2_ros
tf2_ros: [libtf2-ros-dev, python3-tf2-ros, tf2-tools]
visualization_msgs: [libvisualization-msgs-dev, python3-visualization-msgs]
xmlrpcpp: [libxmlrpcpp-dev]
# system keys (base.yaml)
alsa-utils: [alsa-utils]
benchmark: [libbenchmark-dev]
cli11: [libcli11-dev]
eigen: [libeigen3-dev]
# catkin builds googletest from its sources (googletest), besides the headers of gtest's key
gtest: [libgtest-dev, googletest]
imagemagick: [imagemagick]
libasound2-dev: [libasound2-dev]
libboost-dev: [libboost-dev]
libfftw3: [libfftw3-dev]  # bookworm has no libfftw3-3 (upstream base.yaml names it): -dev pulls libfftw3-double3
liblcm-dev: [liblcm-dev]
nlohmann-json-dev: [nlohmann-json3-dev]
libsndfile1-dev: [libsndfile1-dev]
pkg-config: [pkg-config]
stress-ng: [stress-ng]
xvfb: [xvfb]
yaml-cpp: [libyaml-cpp-dev]
# Python keys (python.yaml)
python3-catkin-pkg: [python3-catkin-pkg]
python3-h5py: [python3-h5py]
python3-matplotlib: [python3-matplotlib]
python3-nose: [python3-nose]
python3-numpy: [python3-numpy]
python3-rospkg: [python3-rospkg]
python3-scipy: [python3-scipy]
python3-tqdm: [python3-tqdm]
