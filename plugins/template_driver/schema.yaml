# Parameters of the `template_driver` driver: name, type, default, range and a description with units.
parameters:
  frames:
    type: int
    default: 20
    min: 1
    max: 100000
    description: Frames streamed, then end of data.
  speed_mps:
    type: double
    default: 5.0
    min: 0.0
    max: 50.0
    description: Speed of the straight drive along the map's +x axis [m/s] (frames come at 10 Hz).
  route_length_m:
    type: double
    default: 300.0
    min: 10.0
    max: 100000.0
    description: Length of the straight OSM route along +x from the start [m].
