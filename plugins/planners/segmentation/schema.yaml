# Parameters of the `segmentation` planner (the paper's segmentation baseline Se., Gao et al. 2024;
# method-reference §5.4 row Se.). README.md defines every score term.
parameters:
  weight_osm:
    type: double
    default: 1.2
    min: 0.0
    max: 100.0
    description: Weight of the OSM-proximity goodness (waypoint near the last route window point).
  weight_distance:
    type: double
    default: 0.7
    min: 0.0
    max: 100.0
    description: Weight of the distance goodness (waypoint far from the start).
  weight_angle:
    type: double
    default: 1.4
    min: 0.0
    max: 100.0
    description: Weight of the angle goodness (waypoint bearing near the OSM goal's bearing).
  weight_change:
    type: double
    default: 1.0
    min: 0.0
    max: 100.0
    description: Weight of the change goodness (waypoint near the choices of the last window_s).
  window_s:
    type: double
    default: 2.1
    min: 0.0
    max: 60.0
    description: >-
      Temporal window of the change term: past choices at most this old count (2.1 s = the
      authors' 21 frames at 10 Hz) [s].
  fallback_distance_m:
    type: double
    default: 40.0
    min: 0.1
    max: 1000.0
    description: Only waypoints this close to the OSM goal compete; with none, the OSM goal is the goal [m].
  curves:
    type: int
    default: 100
    min: 1
    max: 100000
    description: Random quadratic Beziers drawn to the goal; the best by traversable fraction + 1/length wins.
  control_range_m:
    type: double
    default: 16.0
    min: 0.0
    max: 500.0
    description: >-
      The control point is the chord's midpoint plus U(-r, r) per axis (16 m = the authors' 100
      cells at 0.16 m) [m].
  segments:
    type: int
    default: 100
    min: 1
    max: 100000
    description: Straight pieces per curve (segments + 1 samples, t = i / segments, as the authors).
  border_cells:
    type: int
    default: 8
    min: 0
    max: 1000
    description: Free cells this close to the grid edge are frontier (§3.1) [cells].
  major_blind_cells:
    type: int
    default: 160
    min: 1
    max: 10000000
    description: Unobserved components at least this big make the free cells next to them frontier [cells].
  min_frontier_cells:
    type: int
    default: 40
    min: 1
    max: 10000000
    description: Smaller frontier clusters are dropped [cells].
  record_candidates:
    type: bool
    default: true
    description: Keep every drawn curve in debug.candidates (for the pictures).
