"""Autoware.AI over ROS 1: the autoware_msgs definitions (the .msg files here), the LaneArray
waypoint_loader publishes, and the adapter process through which the CAV speaks ROS 1."""
