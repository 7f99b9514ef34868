# The result of an intention, checked in the world (object ids of the world).
# status: done, failed, duplicate (refused: already executed) or interrupted.
std_msgs/Header header
string intention_id
string status
ObjectOutcome[] objects
uint32[] disturbed
string text
