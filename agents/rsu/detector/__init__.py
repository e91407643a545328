"""The RSU's built-in detector: frame check, pose, ground, clusters, boxes, classes."""
