# The paper's large-scale evaluation (Section V-A, Table VI, Fig. 10) on a generated city.
#   smdt sim run --config deploy/sim/paper.yaml --out out/run
#   smdt sim sweep --config deploy/sim/paper.yaml --out out/sweep --jobs 2   (results: docs/sim/)
# Table VI: sampling 1 s, 600 s, 90 nodes, 300 vehicles, 10-100 CAV users, 0-10 events.
name: paper
seed: 1  # sweeps use seeds seed, seed + 1, ...
network:
  # 90 non-signalised priority junctions, 322 links (the paper's OSM area has 504):
  # python deploy/sim/build_city_net.py   (netgenerate, seeded; tests check it rebuilds)
  net: city.net.xml
  jam_density_per_lane: 0.1333  # 1/7.5 veh/m: SUMO's 5 m car + 2.5 m gap
demand:
  vehicles: 300
  duration_s: 600  # departures uniform over the first 600 s ("at each sampling time ...")
  min_trip_m: 300
  end_s: 1800  # vehicles still driving then count as unfinished (travel time so far)
cav_users: 50  # 16.7 %, the share of Fig. 10 (b, d)
events:
  count: 5  # E of Fig. 10 (a, c)
  placement: traffic  # where routes go: accidents and crowds happen where people are
  accident_share: 0.5
  start_s: [30, 450]
  duration_s: [120, 300]
  gathering:
    pedestrians: 12  # 12 in a 10 m radius = 0.038 /m² > d_thre (0.02 /m²)
    radius_m: 8
    walking_pace_mps: 1.4  # vehicles creep through the crowd
    drift_mps: 0.3
    min_legs: 3
  accident:
    min_link_m: 40
    position: [0.3, 0.7]
sensing:
  mode: rsu+cav
  rsu_share: 0.2  # RSUs at the busiest 20 % of junctions (18 of 90)
  rsu_range_m: 50  # a roadside RS-LiDAR's useful range for vehicles and pedestrians
  cav_range_m: 50  # CAV onboard LiDAR
  noise_m: 0.3
  dropout: 0.05
cloud:
  a_comfy_mps2: 3.048  # S_thre = v²/(2 a): 45.6 m at 60 km/h, 20.2 m at 40 km/h
  # Absence of evidence is not evidence of absence: an event on a link or junction nobody
  # observes stays open up to this long (cloud/events/hold.py); observed places clear as usual,
  # and a glimpse of the place without the event ends the hold.
  event_hold_s: 300
  # the field detection rules (cloud/events/rules.py): flow conservation through RSU zones,
  # standing vehicles off a queue, CAV users as probes, onboard standing spots. false: only the
  # paper's two criteria (the ablation; `smdt bench events` runs both on the same seeds)
  field_rules: true
  thresholds:
    d_thre_per_m2: 0.02
    gathering_radius_m: 10
    gathering_min_pedestrians: 3
    v_thre_mps: 0.5
    accident_persist_s: 10  # "consistently below v_thre": as Veins' demo (1 m/s for 10 s)
    event_open_s: 1
    event_clear_s: 10
    cav_sensing_range_m: 50
rerouting:
  # SUMO's device (the baseline) on the same CAV users. Defaults (period 0 = only at
  # insertion, a 180-step average) would not react inside a 600 s run; a 30 s period with a
  # 30 s moving average of edge speeds sees an event within about a minute.
  period_s: 30
  adaptation_interval_s: 1
  adaptation_steps: 30
  pre_period_s: 0
sumo:
  step_s: 1.0
  time_to_teleport_s: 600  # longer than any event: the queue behind an accident waits
sweep:
  cav_users: [10, 20, 30, 40, 50, 60, 70, 80, 90, 100]  # 3.3-33.3 % of 300, at E = events_at
  events_at: 5
  events: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]  # at users_at CAV users
  users_at: 50
  seeds: 10
  modes: [dt, static, rerouting]
  full_sensing:  # the ground-truth sensing ablation at these points
    cav_users: [10, 50, 100]
    events: [0, 5, 10]
