"""CAV edge: state uplink, route requests at S_thre, waypoint delivery, links, standalone mode."""
