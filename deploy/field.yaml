# LAB CONFIGURATION: security is OFF here (`transport.insecure: true`, inline demo tokens) so that
# the demo and the tests run on one machine without a CA. Its roads, devices and LiDAR addresses
# are the real field's; before it goes on the field, switch it to TLS as the transport comment
# below says, and give the CAVs and readers `token_sha256` only.
# The Tokyo Tech Smart Mobility R&E Field of the paper's Section IV, as a deployment.
# A square road section (corners A, B, C, D, 76 m a side; left-hand traffic, 20 km/h, priority
# junctions; see field.nod.xml),
# RSUs with 80-beam LiDARs at three corners (A, C, D; none at B), two CAVs, and the cloud.
# Route #1 (default, 206.3 m) runs A-B-C, Route #2 (210.1 m) A-D-C.
# Map frame = the SUMO network's coordinates (metres). Tokens here are demo values for a lab:
# on a real deployment give each CAV (and each reader) only `token_sha256` here and install its
# token on the CAV alone (deploy/install.sh --token FILE; `smdt token` makes one).
site: tokyotech

network:
  net: field.net.xml
  jam_density_per_lane: 0.1333
  speed_limit_kmh: 20

# Lab only: plain TCP/HTTP on loopback (tests, demo). On the field,
# replace `insecure: true` with `tls: {ca: pki/ca.crt, dir: pki}` (`smdt pki init|issue`), use
# tls/ endpoints and https:// links; `smdt acl --config` prints the router's access control.
transport:
  cloud: {mode: router, listen: ["tcp/127.0.0.1:7447"]}
  edge: {mode: client, connect: ["tcp/127.0.0.1:7447"]}
  insecure: true

cloud:
  http:
    host: 127.0.0.1
    port: 8080
    readers: [{name: operator, token: demo-read-token-operator}]  # /metrics and the DT views
  dt_rate_hz: 10
  waypoint_spacing_m: 1.0
  thresholds:
    d_thre_per_m2: 0.01          # 3 pedestrians within 10 m of a junction: 0.0095 /m²
    gathering_radius_m: 10
    gathering_min_pedestrians: 3
    v_thre_mps: 0.5
    accident_persist_s: 3
    event_open_s: 1
    event_clear_s: 10
    fusion_gate_m: 2.0
    fusion_window_s: 0.5
    object_ttl_s: 2.0
    observed_ttl_s: 5.0
    floor_speed_mps: 0.5
    cav_sensing_range_m: 40

# Each RSU is its own Jetson wired to its own RS80 on the unit's factory network: the unit
# (192.168.1.200) sends MSOP to port 6699 and DIFOP to 7788 of the host address set in its web
# page (192.168.1.102, the Jetson's LiDAR-side interface). The receiver binds that address and
# takes packets only from the unit; `smdt demo` moves both onto loopback.
rsus:
  - id: rsu-1
    pose: {x: 6.0, y: -6.0, z: 4.5, yaw_deg: 135}
    range_m: 40
    lidar: {model: RS80, source: udp, host: 192.168.1.102, sensor_host: 192.168.1.200}
    perception: {source: builtin}
  - id: rsu-2
    pose: {x: -82.0, y: 82.0, z: 4.5, yaw_deg: -45}
    range_m: 40
    lidar: {model: RS80, source: udp, host: 192.168.1.102, sensor_host: 192.168.1.200}
    perception: {source: builtin}
  - id: rsu-3
    pose: {x: -82.0, y: -10.0, z: 4.5, yaw_deg: 45}
    range_m: 40
    lidar: {model: RS80, source: udp, host: 192.168.1.102, sensor_host: 192.168.1.200}
    perception: {source: builtin}

cavs:
  - id: cav-1
    name: RoboCar
    token: demo-token-cav-1-robocar
    v_max_kmh: 20
    lidar_model: RS32
    autoware:
      flavour: ai
      waypoint_dir: /var/lib/smdt/cav-1/waypoints
    # The field DBC as it is: SMDT's default signal names, each frame's 4-bit rolling counter
    # checked (a repeated one is a stale frame). A vendor DBC adds `signals:` (see README).
    can: &field_can
      interface: socketcan
      channel: can0
      bitrate: 500000
      dbc: field_vehicle.dbc
      frames:
        VEHICLE_SPEED: {counter: counter}
        GEAR_STATE: {counter: counter}
        AUTONOMY_STATE: {counter: counter}
        SMDT_MODE_CMD: {counter: counter}
    # Probes every 0.1 s with a 0.3 s timeout: a dead radio is called down within
    # 0.3 + 2 x 0.1 s and traffic is on the next one in <= 1 s (`smdt bench links`).
    links:
      - {name: wimax, kind: wimax, priority: 1, http: "http://127.0.0.1:18081", zenoh: "tcp/127.0.0.1:17481", probe_interval_s: 0.1, probe_timeout_s: 0.3}
      - {name: wifi, kind: wifi, priority: 2, http: "http://127.0.0.1:18082", zenoh: "tcp/127.0.0.1:17482", probe_interval_s: 0.1, probe_timeout_s: 0.3}
      - {name: mmwave, kind: mmwave, priority: 3, http: "http://127.0.0.1:18083", zenoh: "tcp/127.0.0.1:17483", probe_interval_s: 0.1, probe_timeout_s: 0.3}
    standalone: {after_s: 1.0, queue_dir: /var/lib/smdt/cav-1/queue, queue_max: 10000}
    destination: {edge: C2E, pos: 28.8}
    default_route: route-1
    sensing_range_m: 40
  - id: cav-2
    name: MiniVan
    token: demo-token-cav-2-minivan
    v_max_kmh: 20
    lidar_model: RS32
    autoware:
      flavour: universe
    can: *field_can
    links:
      - {name: wimax, kind: wimax, priority: 1, http: "http://127.0.0.1:18091", zenoh: "tcp/127.0.0.1:17491", probe_interval_s: 0.1, probe_timeout_s: 0.3}
      - {name: wifi, kind: wifi, priority: 2, http: "http://127.0.0.1:18092", zenoh: "tcp/127.0.0.1:17492", probe_interval_s: 0.1, probe_timeout_s: 0.3}
      - {name: mmwave, kind: mmwave, priority: 3, http: "http://127.0.0.1:18093", zenoh: "tcp/127.0.0.1:17493", probe_interval_s: 0.1, probe_timeout_s: 0.3}
    standalone: {after_s: 1.0, queue_dir: /var/lib/smdt/cav-2/queue, queue_max: 10000}
    destination: {edge: C2E, pos: 28.8}
    default_route: route-1
    sensing_range_m: 40

routes:
  - {id: route-1, name: "Route #1", edges: [O2A, A2B, B2C, C2E], default: true}
  - {id: route-2, name: "Route #2", edges: [O2A, A2D, D2C, C2E]}

poc:
  origin: {edge: O2A, pos: 17.6}     # 15 m before the stop line at A
  destination: {edge: C2E, pos: 28.8}
