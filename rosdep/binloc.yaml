# rosdep keys of binloc's dependencies that the upstream rosdep database (ros/rosdistro
# rosdep/base.yaml) does not have. Register this file once per machine, next to the default
# sources, then `rosdep update` (see README "Installing"):
#   echo "yaml file://$PWD/rosdep/binloc.yaml" | sudo tee /etc/ros/rosdep/sources.list.d/50-binloc.list
libmysofa:
  debian: [libmysofa-dev]
  ubuntu: [libmysofa-dev]
libsamplerate:
  debian: [libsamplerate0-dev]
  ubuntu: [libsamplerate0-dev]
# lcm-gen, which generates binloc_msgs' LCM headers (upstream has liblcm-dev, the library only)
liblcm-bin:
  debian: [liblcm-bin]
  ubuntu: [liblcm-bin]
