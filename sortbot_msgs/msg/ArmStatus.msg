# Progress of a control sequence or one arm step.
# state: running, done, failed, refused or interrupted.
std_msgs/Header header
string intention_id
uint32 part
uint32 step
string state
string kind
string message
