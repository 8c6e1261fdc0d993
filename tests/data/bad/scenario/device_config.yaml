# The robot config is a device: refused at once, never read.
robot_config: /dev/zero
