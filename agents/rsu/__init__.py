"""RSU edge: LiDAR source -> objects in the map frame -> uplink, with health and recording."""
