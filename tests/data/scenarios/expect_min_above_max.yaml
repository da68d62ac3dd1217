experiment: settle
expect:
  at_rest_fraction: {min: 0.9, max: 0.5}
