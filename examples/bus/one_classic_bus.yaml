# Both robots' twelve CiA 402 drives and both F/T sensors on one classic CAN bus at 1 Mbit/s:
# does not fit the 400 us cycle (cograsp bus-budget exits 1 and names the shortest cycle).
cycle_us: 400
margin: 0.2  # a fifth of every cycle kept free for SDO, EMCY and retransmissions
buses:
  - {name: can0, kind: classic, bit_rate: 1000000, drives: 12, ft_sensors: 2}
