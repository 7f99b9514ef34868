"""The robot as a graph of nodes (the paper's Fig. 2): the same node classes on an in-process
bus (``sortbot run``) or as processes on ROS 2-compatible DDS (``sortbot node``/``launch``)."""
