# A confirmed intention: sort objects (ids of map look) into container to.
# id is unique per intention: the control node executes each id at most once.
std_msgs/Header header
string id
uint32 look
string act
uint32[] objects
uint32 to
Action[] solution
