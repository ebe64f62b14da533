# cmake -DCOGRASP=<cli> -DSCENARIO=<yaml> -DDIR=<out> -P record_replay.cmake
# Plans the scenario, compiles its table and runs it in the SIL bench with the cycles recorded:
# DIR/plan/table.bin and DIR/sil/replay.bin, the data the controller replay images link in. The
# table has a knot at every sample, read in place: an interpolated one costs the M7 cycle 6,000
# instructions more than its budget has (docs/controller-image.md).
foreach(step "plan;${SCENARIO};--out;${DIR}/plan;--no-plots" "table;compile;${DIR}/plan;--max-gap;1"
        "sil;${SCENARIO};--plan;${DIR}/plan;--out;${DIR}/sil;--record;--no-plots")
  list(GET step 0 name)
  execute_process(COMMAND ${COGRASP} ${step} OUTPUT_FILE ${DIR}/${name}.log ERROR_FILE ${DIR}/${name}.err
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    file(READ ${DIR}/${name}.err err)
    message(FATAL_ERROR "cograsp ${name} failed (${rc}) while recording the replay:\n${err}")
  endif()
endforeach()
