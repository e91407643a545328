"""CAV edge: state uplink, route requests at S_thre, waypoint delivery, radio links, standalone mode."""
