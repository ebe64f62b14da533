# Images for the MPS2 boards qemu emulates. Test images only for now; the controller image joins
# here (issue 10).
add_library(cograsp_mps2_runtime STATIC mps2/startup.cpp mps2/semihosting.cpp)
target_link_libraries(cograsp_mps2_runtime PUBLIC cograsp_firmware_headers PRIVATE cograsp_warnings)

function(cograsp_mps2_image name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE cograsp_mps2_runtime cograsp_firmware_model cograsp_warnings)
  target_link_options(${name} PRIVATE -nostartfiles -specs=nosys.specs -T${CMAKE_CURRENT_SOURCE_DIR}/mps2/mps2.ld
                      -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map -Wl,--no-warn-rwx-segments)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2/mps2.ld)
endfunction()

cograsp_mps2_image(arith_vectors ${PROJECT_SOURCE_DIR}/tests/firmware/arith_vectors_main.cpp
                   ${PROJECT_SOURCE_DIR}/tests/firmware/vector_table.cpp)
target_link_libraries(arith_vectors PRIVATE cograsp_tables_reader)

# A deliberately bad object for the symbol checker's negative control: it must be flagged.
add_library(symbol_check_canary OBJECT ${PROJECT_SOURCE_DIR}/tests/firmware/symbol_check_canary.cpp)
