"""Stand-ins that speak the same wire as the hardware. Production code never imports this.

`lidar/`, `autoware/`, `vehicle/`, `radio/`, `sumo/` (the one libsumo world), `rigs/`.
"""
