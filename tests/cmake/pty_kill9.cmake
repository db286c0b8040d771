# A recording process killed with -9 after 8 s: at least 7 s of samples are on disk and readable
# (RecordingWriter flushes whole lines within 0.5 s). -DSIM -DCLI -DCHECK -DWORK
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${SIM} --rate 200 --dump-source ${WORK}/source.csv)
execute_process(COMMAND bash -c "
  ${SIM} --rate 200 --duration 15 > ${WORK}/sim.out 2>&1 & sim=$!
  for i in $(seq 50); do [ -s ${WORK}/sim.out ] && break; sleep 0.1; done
  ${CLI} record --port $(head -1 ${WORK}/sim.out) --protocol imuline --duration 30 -o ${WORK}/rec.csv 2> ${WORK}/rec.err & rec=$!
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
if(CMAKE_MATCH_1 LESS 7.0)
  message(FATAL_ERROR "only ${CMAKE_MATCH_1} s of samples survived kill -9 after 8 s, at least 7 s wanted")
endif()
