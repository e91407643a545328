"""Stand-ins that speak the same wire as the hardware. Production code never imports this."""
