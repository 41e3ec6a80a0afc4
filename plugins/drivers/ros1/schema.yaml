# Parameters of the `ros1` driver (README.md, docs/deployment.md): live on a ROS 1 master, or
# open loop from a rosbag (`bag:`). Frames follow REP-105 (map, odom, base_link, the lidar).
parameters:
  bag:
    type: string
    default: ""
    path: true
    description: A .bag file to replay open loop without a master (empty = live on ROS_MASTER_URI).
  sequence:
    type: string
    default: "ros1"
    description: Sequence name given to the frames (result rows, pictures).
  max_frames:
    type: int
    default: -1
    min: -1
    max: 10000000
    description: Bag mode only, scans streamed at most (-1 = all).
  ground_truth:
    type: bool
    default: true
    description: Bag mode only, attach the driven future (from the poses of the bag's later scans).
  future_length_m:
    type: double
    default: 60.0
    min: 1.0
    max: 1000.0
    description: Length of the driven future attached as ground truth [m].
  points_topic:
    type: string
    default: "/points"
    description: sensor_msgs/PointCloud2 scans (Velodyne or Livox layout).
  odometry_topic:
    type: string
    default: ""
    description: nav_msgs/Odometry of base_link; empty = the pose comes from tf (map <- lidar).
  route_topic:
    type: string
    default: "/route"
    description: nav_msgs/Path route in map_frame (newest message); set "" to use route_file or GPS + OSM.
  route_file:
    type: string
    default: ""
    path: true
    description: A guidance_osm.txt-format route in map_frame (route_topic must be "").
  navsat_topic:
    type: string
    default: ""
    description: sensor_msgs/NavSatFix GPS fixes registering osm_route_file into map_frame (empty = off; route_topic must be "").
  gps_file:
    type: string
    default: ""
    path: true
    description: GPS CSV (time_s,lat_deg,lon_deg,alt_m,..., times on the scans' clock), the alternative to navsat_topic.
  osm_route_file:
    type: string
    default: ""
    path: true
    description: The OSM route as a route CSV (lat/lon in driving order, as `orfield osm register --route`), registered to the poses by the GPS fixes.
  registration_min_fixes:
    type: int
    default: 20
    min: 10
    max: 100000
    description: GPS fixes needed before the first registration (no route until then).
  registration_min_travel_m:
    type: double
    default: 30.0
    min: 10.0
    max: 100000.0
    description: Distance the poses must have travelled before the first registration [m].
  registration_min_turn_deg:
    type: double
    default: 60.0
    min: 0.0
    max: 360.0
    description: Spread of the heading the poses must have shown before the first registration (a straight drive leaves the route's along-track position unknown) [deg].
  registration_every_fixes:
    type: int
    default: 50
    min: 1
    max: 1000000
    description: Re-register the route after this many new GPS fixes.
  map_frame:
    type: string
    default: "map"
    description: The planning frame (REP-105 map); poses and the route are in it.
  lidar_frame:
    type: string
    default: ""
    description: The scan's frame; empty = the PointCloud2's header.frame_id.
  intensity_field:
    type: string
    default: "intensity"
    description: PointCloud2 field read as intensity (optional in the cloud; 0 when absent).
  intensity_scale:
    type: double
    default: 1.0
    min: 0.0
    max: 1000.0
    description: Multiplies the intensity (1/255 for sensors reporting 0..255).
  label_field:
    type: string
    default: "label"
    description: Optional PointCloud2 field of SemanticKITTI labels (orfield-bag writes it).
  message_timeout_s:
    type: double
    default: 0.5
    min: 0.01
    max: 60.0
    description: Live, next() returns kTimeout after this long without a scan [s].
  pose_timeout_s:
    type: double
    default: 0.1
    min: 0.0
    max: 10.0
    description: Live, how long next() waits for the scan's tf or odometry [s].
  pose_tolerance_s:
    type: double
    default: 0.1
    min: 0.0
    max: 10.0
    description: Odometry farther than this from a scan's stamp is stale [s].
  pose_jump_m:
    type: double
    default: 5.0
    min: 0.0
    max: 10000.0
    description: A pose moving more than this between consecutive scans rejects the scan (0 = off) [m].
  points_queue:
    type: int
    default: 1
    min: 1
    max: 100
    description: Subscriber queue of the scans (1 = newest only).
  odometry_queue:
    type: int
    default: 50
    min: 1
    max: 1000
    description: Subscriber queue of the odometry.
  publish_queue:
    type: int
    default: 2
    min: 1
    max: 100
    description: Publisher queues.
  path_topic:
    type: string
    default: "/orfield/path"
    description: nav_msgs/Path, the planned path (empty = stop).
  markers_topic:
    type: string
    default: "/orfield/field_markers"
    description: visualization_msgs/MarkerArray, decimated OrField arrows.
  grid_topic:
    type: string
    default: "/orfield/free_space"
    description: nav_msgs/OccupancyGrid, the observation's free space (0 free, 100 not).
  status_topic:
    type: string
    default: "/orfield/status"
    description: std_msgs/String, one JSON object per cycle.
  output_frame:
    type: string
    default: "map"
    enum: [map, lidar]
    description: Frame of the published path, arrows and grid (map, or the scan's lidar frame).
  marker_stride:
    type: int
    default: 10
    min: 1
    max: 1000
    description: Every n-th cell in each direction becomes an arrow.
  marker_min_strength:
    type: double
    default: 0.05
    min: 0.0
    max: 1.0
    description: Cells with a weaker field get no arrow.
  node_name:
    type: string
    default: "orfield"
    description: ROS node name.
  master_timeout_s:
    type: double
    default: 2.0
    min: 0.1
    max: 60.0
    description: Live, how long joining the master may take [s].
