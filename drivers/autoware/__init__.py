"""Autoware's ROS 2 graph from SMDT: bridge, typestore, messages, conversions, AD API routing."""
