"""Traffic monitoring: per-source sequence stats, fusion, what sensors observe, traffic state."""
