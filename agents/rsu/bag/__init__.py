"""RSU recordings: ROS 2 bags (MCAP) with PointCloud2 and object lists, and their replay."""
