# Recording through a real pseudo-terminal: passo-imu-sim with 1 % corrupted frames, 0.5 % dropped,
# garbage between frames and a 1.5 s stall; passo-cli record; every recorded sample must be exactly one
# the device sent (check_recording), none corrupted, and the stall must show as a gap.
# -DSIM -DCLI -DCHECK -DWORK -DPROTOCOL
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${SIM} --protocol ${PROTOCOL} --rate 200 --dump-source ${WORK}/source.csv RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "passo-imu-sim --dump-source failed")
endif()
# The simulator in the background; its first line is the terminal's path. x-IMU3 ASCII carries no
# checksum: a flipped digit is a valid, wrong number nobody can detect, so that protocol is tested with
# garbage, loss and the stall but without corruption.
set(corrupt 0.01)
if(PROTOCOL STREQUAL "ximu3")
  set(corrupt 0)
endif()
execute_process(COMMAND bash -c "${SIM} --protocol ${PROTOCOL} --rate 200 --corrupt ${corrupt} --drop 0.005 --garbage 0.05 --stall 1.5 --stall-at 3 --duration 9 > ${WORK}/sim.out 2>&1 & echo $! > ${WORK}/sim.pid; for i in $(seq 50); do [ -s ${WORK}/sim.out ] && break; sleep 0.1; done")
file(STRINGS ${WORK}/sim.out lines)
list(GET lines 0 pty)
execute_process(COMMAND ${CLI} record --port ${pty} --protocol ${PROTOCOL} --duration 7 -o ${WORK}/rec.csv
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ ${WORK}/sim.pid pid)
string(STRIP "${pid}" pid)
execute_process(COMMAND kill ${pid})
if(NOT code EQUAL 0)
  message(FATAL_ERROR "passo-cli record failed (${code}):\n${out}${err}")
endif()
execute_process(COMMAND ${CHECK} ${WORK}/rec.csv ${WORK}/source.csv ${PROTOCOL} 200 RESULT_VARIABLE code OUTPUT_VARIABLE report ERROR_VARIABLE why)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the recording is not what the device sent: ${why}")
endif()
message(STATUS "${PROTOCOL}: ${report}")
message(STATUS "${err}")
# 7 s at 200 Hz minus the 1.5 s stall and about 1.5 % of frames lost or corrupted: about 1080 samples.
# The simulator streams from its start: what it sent before passo-cli opened the terminal waits there and
# is recorded too, up to a second more on a loaded machine (CI once recorded 1204).
string(REGEX MATCH "samples ([0-9]+)" _ "${report}")
set(samples ${CMAKE_MATCH_1})
if(samples LESS 950 OR samples GREATER 1300)
  message(FATAL_ERROR "${samples} samples recorded, expected about 1080")
endif()
if(NOT err MATCHES "corrupted")
  message(FATAL_ERROR "no link statistics reported:\n${err}")
endif()
