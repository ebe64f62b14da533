# One CAN FD bus (1 Mbit/s arbitration, 5 Mbit/s data) per drive and per F/T sensor: the assignment
# that fits a 400 us cycle with a fifth kept free (cograsp bus-budget --explore shows why: at 1 Mbit/s
# every frame spends about 34 us in its arbitration and end phases, and a worst-case cycle also meets
# every node's heartbeat).
cycle_us: 400
margin: 0.2
buses:
  - {name: r1j1, kind: fd, bit_rate: 1000000, data_bit_rate: 5000000, drives: 1}
  - {name: r1j2, kind: fd, bit_rate: 1000000, data_bit_rate: 5000000, drives: 1}
  - {name: r1j3, kind: fd, bit_rate: 1000000, data_bit_rate: 5000000, drives: 1}
  - {name: r1j4, kind: fd, bit_rate: 1000000, data_bit_rate: 5000000, drives: 1}
  - {name: r1j5, kind: fd, bit_rate: 1000000, data_bit_rate: 5000000, drives: 1}
  - {name: r1j6, kind: fd, bit_rate: 1000000, data_bit_rate: 5000000, drives: 1}
  - {name: r1ft, kind: fd, bit_rate: 1000000, data_bit_rate: 5000000, ft_sensors: 1}
  - {name: r2j1, kind: fd, bit_rate: 1000000, data_bit_rate: 5000000, drives: 1}
  - {name: r2j2, kind: fd, bit_rate: 1000000, data_bit_rate: 5000000, drives: 1}
  - {name: r2j3, kind: fd, bit_rate: 1000000, data_bit_rate: 5000000, drives: 1}
  - {name: r2j4, kind: fd, bit_rate: 1000000, data_bit_rate: 5000000, drives: 1}
  - {name: r2j5, kind: fd, bit_rate: 1000000, data_bit_rate: 5000000, drives: 1}
  - {name: r2j6, kind: fd, bit_rate: 1000000, data_bit_rate: 5000000, drives: 1}
  - {name: r2ft, kind: fd, bit_rate: 1000000, data_bit_rate: 5000000, ft_sensors: 1}
