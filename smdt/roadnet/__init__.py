"""The road network: a SUMO net as numpy arrays, lane pieces, the spatial index and map matching."""
