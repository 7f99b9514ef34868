# The control sequence of one part (one object) of an intention.
std_msgs/Header header
string intention_id
uint32 part
ControlStep[] steps
