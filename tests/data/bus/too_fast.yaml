cycle_us: 400
buses:
  - {name: can0, kind: classic, bit_rate: 2000000, drives: 1}
