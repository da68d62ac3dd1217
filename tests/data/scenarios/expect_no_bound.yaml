experiment: settle
expect:
  at_rest_fraction: {min: 0.9}
  max_penetration_mm:
    stat: max
