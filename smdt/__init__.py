"""SMDT: smart mobility digital twin for LiDAR RSUs, Autoware CAVs and a cloud navigator."""

__version__ = "0.1.0"
