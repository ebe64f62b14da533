# One robot's six drives and its F/T sensor on one CAN bus, as `cograsp bus up` takes it (in the
# spirit of ros2_canopen's bus.yml). The drives are the simulated ones (cograsp can-sim) and their
# EDS; for real drives, name each one's EDS or DCF under `dcf` and add what it needs under `sdo`.
#   cograsp can-sim --interface vcan0 --drives 1,2,3,4,5,6 --ft 20 &
#   cograsp bus up examples/bus/sim_bus.yml --interface vcan0 --enable --log bus.log
options:
  dcf_path: .            # the EDS/DCF files, relative to this file
master:
  node_id: 127
  sync_period: 4000      # µs: six drives and a sensor on classic CAN at 1 Mbit/s (cograsp bus-budget)
  fd: false
  bit_rate: 1000000
  heartbeat_ms: 50
defaults:
  dcf: cograsp_sim_drive.eds
  max_torque_permille: 1000  # 0x6072
  quick_stop_option: 2       # 0x605A: quick-stop ramp, then switch on disabled
nodes:
  joint_1: {node_id: 1}
  joint_2: {node_id: 2}
  joint_3: {node_id: 3, polarity: -1}  # mounted the other way round
  joint_4: {node_id: 4}
  joint_5: {node_id: 5, sdo: [{index: 0x6072, sub_index: 0, value: 800}]}
  joint_6: {node_id: 6}
ft_sensors:
  ft: {node_id: 20}
