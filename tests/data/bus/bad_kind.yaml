cycle_us: 400
buses:
  - {name: can0, kind: ethercat, bit_rate: 1000000, drives: 2}
