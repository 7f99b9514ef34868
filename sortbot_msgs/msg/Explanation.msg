# Why the robot said what it said (the reasoning trace of one turn): the retrieved case
# and its similarity, the topic, the filled slots (filled_slots[i] holds filled_values[i]),
# the map-matching value, the topic-tree nodes still missing, and notes.
# When not known, case_id and topic are empty and similarity and map_match hold no value.
string case_id
float64[] similarity
string topic
string[] filled_slots
string[] filled_values
float64[] map_match
string[] missing
string[] notes
