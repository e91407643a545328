"""Hardware-facing code: `robosense/` (LiDAR), `autoware/` (ROS 2 graph), `can/` (vehicle)."""
