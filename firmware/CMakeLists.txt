# The controller's code. Generic parts (num/, model/) are header-only and shared with the host
# through cograsp_firmware_headers; cograsp_firmware_model is the fixed-point model compiled once.
add_library(cograsp_firmware_model STATIC model/fixed_model.cpp)
target_link_libraries(cograsp_firmware_model PUBLIC cograsp_firmware_headers PRIVATE cograsp_warnings)

# The controller (admittance, position loop, supervisor) in fixed point over the table reader.
add_library(cograsp_firmware_control STATIC control/fixed_controller.cpp)
target_link_libraries(cograsp_firmware_control PUBLIC cograsp_firmware_model cograsp_tables_reader PRIVATE cograsp_warnings)

# A recorded run replayed through the controller: the same code in the image and on the host.
add_library(cograsp_firmware_replay STATIC app/replay.cpp)
target_link_libraries(cograsp_firmware_replay PUBLIC cograsp_firmware_control PRIVATE cograsp_warnings)

if(CMAKE_CROSSCOMPILING)
  add_subdirectory(targets)
endif()
