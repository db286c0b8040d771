# passo-cli simulate + calibrate, end to end through files, and its bad-input messages.
# -DCLI=passo-cli -DWORK=scratch folder
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

include(${CMAKE_CURRENT_LIST_DIR}/run_cli.cmake)

run(0 "ferraris: 11601 samples" simulate ferraris -o ferraris --seed 3)
run(0 "mag-rotation" simulate mag-rotation -o mag --seed 3)
run(0 "gyro-rest" simulate gyro-rest -o rest --seed 3)
run(0 "six-position from 9 poses" calibrate accel ferraris.csv -o cal.json)
run(0 "rotations from .* 3 turns" calibrate gyro ferraris.csv -o cal.json)
run(0 "coverage" calibrate mag mag.csv -o cal.json --field-ut 48)
file(READ ${WORK}/cal.json cal)
foreach(key "\"format\": \"passo-calibration\"" "\"accel\"" "\"gyro\"" "\"mag\"" "\"g_sensitivity\"" "\"field_uT\": 48")
  if(NOT cal MATCHES "${key}")
    message(FATAL_ERROR "cal.json lacks ${key}:\n${cal}")
  endif()
endforeach()
# A later gyro rest keeps the accel and mag blocks.
run(0 "rest from" calibrate gyro rest.csv -o cal.json)
file(READ ${WORK}/cal.json cal)
if(NOT cal MATCHES "\"accel\"" OR NOT cal MATCHES "\"mag\"" OR NOT cal MATCHES "\"method\": \"rest\"")
  message(FATAL_ERROR "updating the gyro block lost the others:\n${cal}")
endif()

# The Calibration page's sessions without a turntable: the accelerometer from the faces and edges, the
# gyro's bias from the rest and its gain from the turns between those poses (Tedaldi et al. 2014).
run(0 "faces-and-edges" simulate faces-and-edges -o edges --seed 3)
run(0 "free-hand from 12 poses" calibrate accel edges.csv -o field.json)
run(0 "flips from" calibrate gyro rest.csv --flips edges.csv -o field.json)
file(READ ${WORK}/field.json field)
string(JSON gyroMethod GET "${field}" gyro method)
if(NOT gyroMethod STREQUAL "flips")
  message(FATAL_ERROR "the gyro's gain from the flips: method ${gyroMethod}")
endif()
# Flips that cannot fix the gain (a rest session's none) are refused, and the file keeps its gyro block.
run(2 "passo-cli: rest.csv: no gyro gain from its poses: 0 moves between still poses" calibrate gyro rest.csv --flips rest.csv -o field.json)
file(READ ${WORK}/field.json after)
string(JSON gyroMethod GET "${after}" gyro method)
if(NOT gyroMethod STREQUAL "flips")
  message(FATAL_ERROR "a refused gyro calibration changed field.json: method ${gyroMethod}")
endif()

# Bad input: exit 2, one line naming the file and what is missing; no file written.
run(2 "passo-cli: rest.csv: not enough static poses: no pose with the .* axis along gravity" calibrate accel rest.csv -o new.json)
if(EXISTS ${WORK}/new.json)
  message(FATAL_ERROR "a failed calibration wrote new.json")
endif()
run(2 "passo-cli: .*never still long enough" calibrate gyro mag.csv -o new.json)
run(2 "passo-cli: missing.csv: cannot open" calibrate mag missing.csv -o new.json)
run(2 "passo-cli: unknown scenario 'moonwalk'" simulate moonwalk -o x)
file(WRITE ${WORK}/broken.json "{\"format\": \"passo-calibration\", \"version\": 1,\n \"accel\": {\"bias\": [1, 2]}}")
run(2 "passo-cli: broken.json: accel.bias: expected an array of 3 numbers" calibrate accel ferraris.csv -o broken.json)
file(WRITE ${WORK}/syntax.json "{\"format\": \n  \"passo-calibration\",, }")
run(2 "passo-cli: syntax.json:2:23: invalid JSON" calibrate accel ferraris.csv -o syntax.json)
