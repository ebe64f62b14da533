# CAN: the CANopen protocol pieces the firmware runs (SDO client and server; header-only frame
# codecs and the CiA 402 state machine), built for the host and for Cortex-M; and the bus-time
# budget, host only.
add_library(cograsp_can_protocol STATIC sdo.cpp drive_configuration.cpp cia402_master.cpp can_ft_sensor.cpp)
target_link_libraries(cograsp_can_protocol PUBLIC cograsp_firmware_headers PRIVATE cograsp_warnings)

if(NOT CMAKE_CROSSCOMPILING)
  add_library(cograsp_can_budget STATIC bus_budget.cpp)
  target_link_libraries(cograsp_can_budget PUBLIC cograsp_firmware_headers PRIVATE cograsp_warnings)
  # The simulated devices and the SocketCAN bus (Linux hosts: cograsp can-sim, the tests).
  add_library(cograsp_can_sim STATIC eds.cpp candump_log.cpp sim_object_dictionary.cpp sim_drive_node.cpp sim_ft_node.cpp socketcan_bus.cpp)
  target_link_libraries(cograsp_can_sim PUBLIC cograsp_can_protocol PRIVATE cograsp_warnings)
endif()
