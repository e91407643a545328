"""Bridge backends, picked by name: rclpy, zenoh-bridge-ros2dds, rmw_zenoh."""
