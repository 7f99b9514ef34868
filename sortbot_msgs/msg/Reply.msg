# A robot turn (contracts section 2). intention: empty or one.
# answered: an inform turn; count is -1 unless the answer is a count.
# heard: the utterance this turn answers; event: what an unasked turn is about
# (greeting, outcome, stale_map, map_back, resumed), empty for an answer.
# explanation: the turn's reasoning trace (beside contracts section 2, not in it).
std_msgs/Header header
string heard
string event
string text
string act
string[] slots
Intention[] intention
bool answered
int32 count
uint32[] answer_objects
Explanation explanation
