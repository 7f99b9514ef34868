# What happened to one object; kind is empty when it was placed.
uint32 object_id
bool placed
uint32 container
string kind
string message
