# Regenerates the firmware test vectors' table and compares it with the committed one.
execute_process(COMMAND ${GENERATOR} --cpp ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${GENERATOR} --cpp failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${COMMITTED} RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "${COMMITTED} is out of date: regenerate it with `table_seeds --cpp ${COMMITTED}`")
endif()
