# One object of the semantic map (eq. 13 of Lin et al. 2018).
# container: the id of the container it lies in, 0 when none (or not known).
uint32 id
string name
string color
string shape
geometry_msgs/Point position
float64 size
geometry_msgs/Quaternion orientation
uint32 container
