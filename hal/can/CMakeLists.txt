# CAN frame layouts and the bus-time budget (host side of the SocketCAN backend).
add_library(cograsp_can_budget STATIC bus_time.cpp)
target_link_libraries(cograsp_can_budget PUBLIC cograsp_firmware_headers PRIVATE cograsp_warnings)
