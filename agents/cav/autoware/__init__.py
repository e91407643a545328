"""The CAV's Autoware side: what it listens to, and the sinks that load a route (AI, Universe)."""
