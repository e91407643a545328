"""RSU edge: LiDAR (or Autoware) perception -> objects in the map frame -> uplink, with health.

`daemon` is `smdt rsu` (and `smdt rsu replay`), `node.RsuNode` one RSU's main loop; `perception`
(detector + tracking, or Autoware) feeds it, `uplink` and `health` send, `bag` records and replays.
"""
