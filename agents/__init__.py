"""Edge agents: the RSU and CAV daemons."""
