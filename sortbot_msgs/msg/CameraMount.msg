# Where the Kinect is mounted: the parameters of eq. 12 (rad, m).
std_msgs/Header header
float64 theta
float64 d
float64 l
float64 h
