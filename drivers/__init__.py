"""Hardware-facing code: RoboSense LiDAR, CAN vehicle interface, Autoware bridge."""
