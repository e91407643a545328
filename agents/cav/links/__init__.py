"""The CAV's radio links: probes, quality, the policy that picks one, standalone mode, sessions."""
