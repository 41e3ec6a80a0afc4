# Parameters of the `template_field` field source: name, type, default, range and a description with units.
parameters:
  lookahead_m:
    type: double
    default: 10.0
    min: 0.5
    max: 100.0
    description: The field points from the ego to the route point this far ahead along the route window [m].
  strength:
    type: double
    default: 1.0
    min: 0.0
    max: 1.0
    description: Length of every field vector (the field's confidence, 0 = no opinion).
