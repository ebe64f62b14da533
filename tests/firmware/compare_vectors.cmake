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
message(STATUS "${n} vector sets bit-identical on the host and on ${MACHINE}:\n${host_out}")
