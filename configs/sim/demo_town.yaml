# The town of `make demo` (configs/ablation/demo_manoeuvres.yaml): the European core of
# configs/sim/european.yaml on short blocks (30 m instead of 70 m, 200 m square), more diagonal
# roads (their acute junctions make right turns sharper than 135 deg: uturn_right) and two 10 m
# roundabouts (their counter-clockwise rings: uturn_left), so a few hundred frames of a drive hold
# straight roads, left and right turns and both U-turn categories of the summary.
sequence: "00"
frames: 200
seed: 1
anchor: {lat_deg: 49.0114, lon_deg: 8.4165}   # Karlsruhe (KITTI)
town:
  style: european
  size_m: 200.0
  block_m: 30
  junction_jitter_m: 5.0
  lane_width_m: 3.0
  lanes_min: 1
  lanes_max: 2
  oneway_probability: 0.2
  parking_probability: 0.6
  parking_width_m: 2.2
  sidewalk_width_m: 2.5
  curb_height_m: 0.15
  edge_drop_probability: 0.15
  diagonal_probability: 0.3
  curve_probability: 0.3
  curve_bulge_m: 10.0
  roundabouts: 2                # two inner junctions become one-way rings
  roundabout_radius_m: 10.0
  setback_min_m: 0.3
  setback_max_m: 1.5
  building_gap_probability: 0.12
  building_height_min_m: 10.0
  building_height_max_m: 22.0
  building_depth_m: 14.0
  tree_spacing_m: 25.0
  pole_spacing_m: 30.0
  fence_probability: 0.1
  parked_car_probability: 0.7
  slope_percent: 1.5
  grass_fraction: 0.2
  ground_cell_m: 0.5
lidar:
  model: hdl64e          # hdl64e | livox_mid360
  mount_height_m: 1.73
  range_noise_m: 0.02
  dropout: 0.02
  max_range_m: 0        # 0 = the model's (120 m HDL-64E, 40 m Livox)
  min_range_m: 2.5
  azimuth_step_deg: 0.1728
  livox_points: 20000
ego:
  speed_max_mps: 8.0
  lateral_accel_mps2: 2.0
  accel_mps2: 1.2
  decel_mps2: 2.0
  smoothing_m: 7.0
  u_turn: true
  rate_hz: 10.0
  odometry_drift_percent: 0.0
  odometry_yaw_drift_deg_per_100m: 0.0
osm_noise:
  offset_min_m: 1.0
  offset_max_m: 6.0
  rotation_max_deg: 3.0
  jitter_m: 0.8
  decimation_m: 15.0
  missing_branch_probability: 0.1
  spurious_ways: 3
  centreline_shift_m: 1.0
