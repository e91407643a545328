"""What the RSU perceives: one protocol, from its LiDAR (built-in detector) or from Autoware."""
