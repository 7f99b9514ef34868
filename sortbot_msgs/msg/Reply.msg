# A robot turn (contracts section 2). intention: empty or one.
# answered: an inform turn; count is -1 unless the answer is a count.
std_msgs/Header header
string text
string act
string[] slots
Intention[] intention
bool answered
int32 count
uint32[] answer_objects
