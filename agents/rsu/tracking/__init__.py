"""Multi-object tracking of the RSU's detections: Kalman tracks, assignment, track boxes."""
