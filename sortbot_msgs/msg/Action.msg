# One step of a solution: op is move, open, close or home (robot frame, m).
string op
geometry_msgs/Point xyz
