# passo-cli analyze end to end: a simulated walk with its calibration, the JSON and the CSV; bad input.
# -DCLI=passo-cli -DWORK=scratch folder
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

include(${CMAKE_CURRENT_LIST_DIR}/run_cli.cmake)

run(0 "walk-100" simulate walk-100 -o walk --seed 5)
run(0 "free-hand" simulate free-hand -o poses --seed 5)
run(0 "ferraris" simulate ferraris -o flips --seed 5)
run(0 "" calibrate accel poses.csv -o cal.json)
run(0 "" calibrate gyro flips.csv -o cal.json)
run(0 "20 strides \\(18 in the summary\\)" analyze walk.csv --calibration cal.json --json out.json --csv strides.csv)

file(READ ${WORK}/out.json json)
string(JSON format GET "${json}" format)
string(JSON strides LENGTH "${json}" strides)
string(JSON used GET "${json}" summary strides)
string(JSON length GET "${json}" summary stride_length_m mean)
string(JSON firstDuration TYPE "${json}" strides 0 duration_s)
if(NOT format STREQUAL "passo-analysis" OR NOT strides EQUAL 20 OR NOT used EQUAL 18)
  message(FATAL_ERROR "unexpected analysis JSON: format ${format}, ${strides} strides, ${used} used")
endif()
# The seed's cadence 100: 1.27 m strides (truth of the simulated walk); 1 cm tolerance.
if(length LESS 1.26 OR length GREATER 1.28)
  message(FATAL_ERROR "mean stride length ${length} m, expected 1.27 m")
endif()
if(NOT firstDuration STREQUAL "NULL")
  message(FATAL_ERROR "the first stride has no heel strike before it: its duration must be null, not ${firstDuration}")
endif()
file(STRINGS ${WORK}/strides.csv rows)
list(LENGTH rows count)
if(NOT count EQUAL 21)
  message(FATAL_ERROR "strides.csv has ${count} lines, expected a header and 20 strides")
endif()
list(GET rows 0 header)
if(NOT header MATCHES "^index,start_s,end_s,heel_strike_s,.*length_m,duration_s,speed_mps")
  message(FATAL_ERROR "strides.csv header: ${header}")
endif()

# The unit's calibration from a workspace (the one the GUI's wizard stored under the recording's
# `# device:`), used when no --calibration is given: the same strides as with the file.
file(READ ${WORK}/walk.csv walkText)
string(REGEX REPLACE "^([^\n]*\n)" "\\1# device: unit-5\n" walkText "${walkText}")
file(WRITE ${WORK}/walkdev.csv "${walkText}")
run(0 "" analyze walkdev.csv --workspace ws.passo --json nominal.json)  # creates it; no calibration yet
execute_process(COMMAND ${SQLITE3} ws.passo "INSERT INTO calibration(device, created, calibration_json) VALUES('unit-5', '2026-12-14T09:00:00Z', readfile('cal.json'))"
                WORKING_DIRECTORY ${WORK} RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "sqlite3 could not store the calibration")
endif()
# The message dates the calibration by its file's own `created` (the day `calibrate` ran: any day).
run(0 "unit-5's calibration of 20[0-9][0-9]-[01][0-9]-[0-3][0-9]T" analyze walkdev.csv --workspace ws.passo --json fromws.json)
file(READ ${WORK}/fromws.json fromws)
string(JSON wsLength GET "${fromws}" summary stride_length_m mean)
if(NOT wsLength STREQUAL length)
  message(FATAL_ERROR "with the workspace's calibration ${wsLength} m, with the file ${length} m")
endif()

# SI output: analysable without a calibration file.
run(0 "walk-90" simulate walk-90 -o walksi --seed 6 --si)
file(STRINGS ${WORK}/walksi.csv units REGEX "^# units:")
if(NOT units STREQUAL "# units: acc=m/s^2 gyr=rad/s mag=uT")
  message(FATAL_ERROR "simulate --si wrote '${units}'")
endif()
run(0 "20 strides" analyze walksi.csv --json walksi.json)
# The seed's gait-phase detector in place of SHOE: the same 20 strides; a detector it does not know is refused.
run(0 "20 strides" analyze walksi.csv --stance-detector gyro)
run(2 "--stance-detector: glrt not in" analyze walksi.csv --stance-detector glrt)

# BIDS motion export of the raw recording.
run(0 "samples -> .*sub-07_task-walk_tracksys-imu" bids walk.csv --calibration cal.json --out bids --subject 07)
if(NOT EXISTS ${WORK}/bids/sub-07/motion/sub-07_task-walk_tracksys-imu_channels.tsv)
  message(FATAL_ERROR "bids: no channels.tsv")
endif()
run(2 "letters and digits" bids walk.csv --out bids --subject 0_7)

# Bad input: exit 2, one line, and no output file.
run(0 "" simulate gyro-rest -o rest --seed 5)
run(2 "passo-cli: rest.csv: no walking found" analyze rest.csv --json rest.json)
if(EXISTS ${WORK}/rest.json)
  message(FATAL_ERROR "a refused analysis wrote rest.json")
endif()
run(2 "passo-cli: missing.csv: cannot open" analyze missing.csv --json x.json)

run(2 "passo-cli: unknown placement 'nose'" analyze walk.csv --placement nose)
# A foot's recording said to be from the lower back: refused for its angular rates, not given strides.
run(2 "placement waist: .*does not move like a lower back" analyze walk.csv --placement waist)
file(WRITE ${WORK}/bad.csv "time_s,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n0,0,0,9.8,0,0,0\n0.01,0,zero,9.8,0,0,0\n")
run(2 "passo-cli: bad.csv:3:3: not a number: 'zero'" analyze bad.csv --json bad.json)

# Treadmill mode: the simulated belt at 4 km/h and 5 % grade, steady strides between 10 and 50 s.
run(0 "" simulate treadmill -o belt --seed 3 --si)
run(0 "treadmill: belt (3\\.99[89]|4\\.0[0-2])[0-9]* km/h, incline (4\\.9|5\\.0)[0-9]* % over [0-9]+ strides"
    analyze belt.csv --treadmill --from 10 --to 50 --json belt.json)
file(READ ${WORK}/belt.json belt)
string(JSON beltKmh GET "${belt}" treadmill belt_speed_kmh)
if(beltKmh LESS 3.98 OR beltKmh GREATER 4.02)
  message(FATAL_ERROR "treadmill belt speed in the JSON: ${beltKmh} km/h")
endif()
run(2 "--treadmill: no stride in the summary inside the window" analyze belt.csv --treadmill --from 500)
