"""SMDT: smart mobility digital twin for LiDAR RSUs, Autoware CAVs and a cloud navigation service."""

__version__ = "0.1.0"
