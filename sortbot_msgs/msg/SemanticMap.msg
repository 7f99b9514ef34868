# What the robot sees on the table; look counts the camera frames perceived.
std_msgs/Header header
uint32 look
SemanticObject[] objects
