# One step of a control sequence: a joint trajectory, or (gripper not empty)
# a gripper open/close; object_id -1 and width -1 when not given.
string label
trajectory_msgs/JointTrajectory trajectory
string gripper
int32 object_id
float64 width
bool cartesian
