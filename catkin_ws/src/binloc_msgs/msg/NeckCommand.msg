# Command for the head's joints (the component's joint command port; the CAN neck driver obeys it).
# Joints as data, as sensor_msgs/JointState: name[i] is commanded with mode[i] and velocity[i] or
# position[i]. A driver that receives no command for its watchdog time (0.3 s) stops the motor.
std_msgs/Header header
uint8 VELOCITY=0             # follow velocity[i] (rad/s, REP-103: counter-clockwise seen from above)
uint8 POSITION=1             # go to position[i] (rad, 0 = head facing the base's +x)
string[] name
uint8[] mode
float64[] velocity
float64[] position
