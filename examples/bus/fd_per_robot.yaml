# One CAN FD bus per robot (1 Mbit/s arbitration, 5 Mbit/s data): six drives and the F/T sensor each.
cycle_us: 400
margin: 0.2
buses:
  - {name: can0, kind: fd, bit_rate: 1000000, data_bit_rate: 5000000, drives: 6, ft_sensors: 1}
  - {name: can1, kind: fd, bit_rate: 1000000, data_bit_rate: 5000000, drives: 6, ft_sensors: 1}
