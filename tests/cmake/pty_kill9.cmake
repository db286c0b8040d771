# A recording process killed with -9 after 8 s: at least 7 s of samples are on disk and readable
# (RecordingWriter flushes whole lines within 0.5 s). -DSIM -DCLI -DCHECK -DWORK
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${SIM} --rate 200 --dump-source ${WORK}/source.csv)
execute_process(COMMAND bash -c "
  ${SIM} --rate 200 --duration 15 > ${WORK}/sim.out 2>&1 & sim=$!
  for i in $(seq 50); do [ -s ${WORK}/sim.out ] && break; sleep 0.1; done
  ${CLI} record --port $(head -1 ${WORK}/sim.out) --protocol imuline --duration 30 -o ${WORK}/rec.csv --workspace ${WORK}/ws.sqlite --patient PD-1 2> ${WORK}/rec.err & rec=$!
  sleep 8
  kill -9 $rec
  kill $sim
  wait" RESULT_VARIABLE code)
execute_process(COMMAND ${CHECK} ${WORK}/rec.csv ${WORK}/source.csv imuline 200 RESULT_VARIABLE code OUTPUT_VARIABLE report
                ERROR_VARIABLE why)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the recording left by kill -9 is not readable or not what was sent: ${why}")
endif()
message(STATUS "after kill -9: ${report}")
string(REGEX MATCH "last device time ([0-9.]+)" _ "${report}")
set(seconds ${CMAKE_MATCH_1})
# The workspace holds the same samples, committed chunk by chunk; the next recording recovers it.
execute_process(COMMAND sqlite3 ${WORK}/ws.sqlite "SELECT samples FROM recording WHERE finished IS NULL" OUTPUT_VARIABLE stored)
string(STRIP "${stored}" stored)
if(stored LESS 1400)
  message(FATAL_ERROR "the workspace kept ${stored} samples of an unfinished recording, expected about 1600")
endif()
message(STATUS "unfinished recording in the workspace: ${stored} samples")
if(seconds LESS 7.0)
  message(FATAL_ERROR "only ${seconds} s of samples survived kill -9 after 8 s, at least 7 s wanted")
endif()
