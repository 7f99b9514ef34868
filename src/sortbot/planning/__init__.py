"""The solution parsing node: intention → waypoints → IK → checked joint trajectories."""
