"""CAV edge: state uplink, route requests at S_thre, waypoint delivery, links, standalone mode.

Rooms, from the wire inwards:
- links (one per radio): `probe` (GET /healthz through the link) -> `links` (mwan3-style
  tracker) -> `policy` (which link carries traffic); `zenoh_links` (one client session per
  radio), `cloud_client` (HTTP per radio);
- uplink: `uplink` (in flight / resend / queue), `outbox` (disk queue, seq counters),
  `standalone` (no link for after_s);
- route service: `geometry` (distance to the next junction), `route_logic` (S_thre trigger,
  push verdicts), `route_fetch` (ask, download, check), `route_service` (rounds on a worker),
  `timing` (T_svc terms), `driven` (the route being driven, kept on disk; default route);
- Autoware: `inputs` (pose, velocity, objects), `waypoints` + `install` + `autoware_ai`
  (waypoint_loader), `autoware_universe` (AD API), `delivery` (the sink interface);
  `local_command` (a destination from the vehicle);
- `parts` builds all of it from the deployment, `agent` runs one loop step, `daemon` is
  `smdt cav`.
"""
