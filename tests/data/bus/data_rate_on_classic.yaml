cycle_us: 400
buses:
  - {name: can0, kind: classic, bit_rate: 1000000, data_bit_rate: 5000000, drives: 1}
