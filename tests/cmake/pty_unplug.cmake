# Unplugging the device mid-recording and plugging it back: passo-imu-sim closes its terminal after 3 s
# and opens a new one behind the same link 1.5 s later; the session goes on, the gap is marked, every
# sample recorded is one the device sent. -DSIM -DCLI -DCHECK -DWORK
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${SIM} --rate 200 --dump-source ${WORK}/source.csv)
execute_process(COMMAND bash -c "
  ${SIM} --rate 200 --link ${WORK}/ttyIMU --disconnect-at 3 --reconnect-after 1.5 --duration 10 > ${WORK}/sim.out 2>&1 & sim=$!
  for i in $(seq 50); do [ -e ${WORK}/ttyIMU ] && break; sleep 0.1; done
  ${CLI} record --port ${WORK}/ttyIMU --protocol imuline --duration 8 -o ${WORK}/rec.csv 2> ${WORK}/rec.err
  echo $? > ${WORK}/rec.code
  kill $sim; wait")
file(READ ${WORK}/rec.code code)
file(READ ${WORK}/rec.err err)
if(NOT code EQUAL 0 OR NOT err MATCHES "1 reconnections")
  message(FATAL_ERROR "the session did not survive the unplugging (exit ${code}):\n${err}")
endif()
file(READ ${WORK}/rec.csv csv)
if(NOT csv MATCHES "# note: link lost" OR NOT csv MATCHES "# note: link back")
  message(FATAL_ERROR "the gap is not marked in the recording")
endif()
execute_process(COMMAND ${CHECK} ${WORK}/rec.csv ${WORK}/source.csv imuline 200 RESULT_VARIABLE code OUTPUT_VARIABLE report
                ERROR_VARIABLE why)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the recording is not what the device sent: ${why}")
endif()
message(STATUS "unplugged and back: ${report}")
string(REGEX MATCH "last device time ([0-9.]+)" _ "${report}")
if(CMAKE_MATCH_1 LESS 6.0)
  message(FATAL_ERROR "recording stopped at ${CMAKE_MATCH_1} s: it did not continue after the reconnection")
endif()
