"""CAV edge: state uplink, route requests at S_thre, waypoint delivery, links, standalone mode.

`daemon` is `smdt cav`, `node.CavNode` builds every part from the deployment and runs the 10 Hz
step; `links` (probes, quality, policy, per-radio sessions and HTTP), `uplink` (live or queued
on disk), `routing` (the route service), `autoware` (inputs and route sinks).
"""
