# Runs the arithmetic vectors natively (HOST) and in a Cortex-M image under qemu (IMAGE on MACHINE)
# and fails unless both print exactly the same lines.
execute_process(COMMAND ${HOST} OUTPUT_VARIABLE host_out RESULT_VARIABLE host_rc)
execute_process(COMMAND ${QEMU} -M ${MACHINE} -nographic -monitor none -semihosting-config enable=on,target=native
                        -kernel ${IMAGE}
                OUTPUT_VARIABLE image_out ERROR_VARIABLE image_err RESULT_VARIABLE image_rc TIMEOUT 120)
if(NOT host_rc EQUAL 0 OR NOT image_rc EQUAL 0)
  message(FATAL_ERROR "host exit ${host_rc}, image exit ${image_rc}\n${image_out}${image_err}")
endif()
set(image_all "${image_out}${image_err}")
if(NOT host_out STREQUAL image_all)
  message(FATAL_ERROR "results differ\nhost:\n${host_out}\n${MACHINE}:\n${image_all}")
endif()
string(REGEX MATCHALL "\n" lines "${host_out}")
list(LENGTH lines n)
# Two empty outputs would be equal too: every vector set must have printed its line.
string(REGEX MATCHALL "[a-z0-9_]+ [0-9]+ [0-9a-f]+\n" sets "${host_out}")
list(LENGTH sets ran)
if(NOT n EQUAL EXPECT_SETS OR NOT ran EQUAL EXPECT_SETS)
  message(FATAL_ERROR "${n} lines, ${ran} of them vector sets, expected ${EXPECT_SETS}:\n${host_out}")
endif()
message(STATUS "${n} vector sets bit-identical on the host and on ${MACHINE}:\n${host_out}")
