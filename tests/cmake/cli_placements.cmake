# passo-cli analyze for the shank and thigh (simulated) and the lower back, end to end on a real lower-back walk (Mobilise-D example HA/001,
# Test5 Trial1: a straight walk; the references give 9-10 initial contacts, cadence ~100 steps/min):
# the JSON has what a lower-back sensor measures and lacks what it cannot (absent keys, not zeros), the
# personal constant from fit-model changes the lengths, and what is refused is refused.
# -DCLI=passo-cli -DTRIAL=mobgap csv -DWORK=scratch folder
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
include(${CMAKE_CURRENT_LIST_DIR}/run_cli.cmake)

function(json_get out_var json)
  string(JSON value ERROR_VARIABLE error GET "${json}" ${ARGN})
  if(error)
    set(${out_var} "ABSENT" PARENT_SCOPE)
  else()
    set(${out_var} "${value}" PARENT_SCOPE)
  endif()
endfunction()

# An analysis JSON's mean stride length within [lo, hi] m and its length model matching `model`.
function(expect_length_and_model json_file lo hi model what)
  file(READ ${WORK}/${json_file} json)
  json_get(length "${json}" summary stride_length_m mean)
  json_get(lengthModel "${json}" quality length_model)
  if(length LESS ${lo} OR length GREATER ${hi} OR NOT lengthModel MATCHES "${model}")
    message(FATAL_ERROR "${what}: stride length ${length} m, model '${lengthModel}'")
  endif()
endfunction()

# Shank and thigh, simulated (walk-100 on the simulated leg, raw counts of a random unit): the shank has
# stance and swing, the thigh has not; both sensors together give the double-segment model.
run(0 "" simulate shank-walk-100 -o shank --seed 5)
run(0 "" simulate thigh-walk-100 -o thigh --seed 5)
run(0 "19 strides \\(18 in the summary\\), 1 walking bouts" analyze shank.csv --leg-length 0.79 --json shank.json)
file(READ ${WORK}/shank.json shank)
json_get(shankStance "${shank}" summary stance_pct mean)
json_get(shankToeOff "${shank}" strides 3 toe_off_s)
json_get(shankCadence "${shank}" summary cadence_steps_per_min)
json_get(shankRule "${shank}" summary summary_rule)
if(NOT shankRule STREQUAL "strides with no flag (partial, low_quality)")  # a shank cannot tell a turn
  message(FATAL_ERROR "shank: ${shankRule}")
endif()
if(shankStance LESS 45 OR shankStance GREATER 65 OR shankToeOff STREQUAL "ABSENT" OR shankCadence LESS 99
   OR shankCadence GREATER 101)
  message(FATAL_ERROR "shank: stance ${shankStance} %, toe-off ${shankToeOff}, cadence ${shankCadence}")
endif()
run(0 "" analyze thigh.csv --leg-length 0.79 --json thigh.json)
file(READ ${WORK}/thigh.json thigh)
json_get(thighStance "${thigh}" summary stance_pct)
json_get(thighLength "${thigh}" summary stride_length_m mean)
if(NOT thighStance STREQUAL "ABSENT" OR thighLength LESS 1.1 OR thighLength GREATER 1.4)
  message(FATAL_ERROR "thigh: stance ${thighStance}, stride length ${thighLength} (truth 1.27 m)")
endif()
run(0 "" analyze shank.csv --thigh thigh.csv --leg-length 0.79 --json pair.json)
file(READ ${WORK}/pair.json pair)
json_get(pairModel "${pair}" quality length_model)
if(NOT pairModel MATCHES "double segment")
  message(FATAL_ERROR "shank with thigh: ${pairModel}")
endif()
run(2 "--thigh goes with a shank recording" analyze thigh.csv --thigh shank.csv --leg-length 0.79)
# A constant belongs to its model: the pair's does not apply to the shank alone. The calibration walk:
# 19 strides of 1.27 m between the first and the last heel strike.
run(0 "K = " fit-model shank.csv --thigh thigh.csv --leg-length 0.79 --distance 24.13 -o pair.model.json)
file(READ ${WORK}/pair.model.json pairModelFile)
json_get(pairModelName "${pairModelFile}" length_model)
if(NOT pairModelName STREQUAL "double-segment")
  message(FATAL_ERROR "fit-model with --thigh wrote the ${pairModelName} model")
endif()
run(0 "" analyze shank.csv --thigh thigh.csv --leg-length 0.79 --model pair.model.json --json pairk.json)
file(READ ${WORK}/pairk.json pairk)
json_get(pairkLength "${pairk}" summary stride_length_m mean)
if(pairkLength LESS 1.25 OR pairkLength GREATER 1.29)
  message(FATAL_ERROR "the pair with its fitted K: stride length ${pairkLength} m (truth 1.27 m)")
endif()
run(2 "this constant is for the double-segment model, not the pendulum model" analyze shank.csv --leg-length 0.79
    --model pair.model.json)

# The seed's walking-speed calibration: the same leg walked at cadences 90, 110 and 120 (19 strides of 1.16,
# 1.33 and 1.38 m between the first and last heel strike), L = a V + b through them; walk-100's strides then
# take their length from their time alone, no leg length given (truth 1.27 m; the line misses it by ~3 %).
foreach(cadence 90 110 120)
  run(0 "" simulate shank-walk-${cadence} -o shank${cadence} --seed 5)
endforeach()
run(0 "L = .* V \\+ .* from 3 walks" fit-model shank90.csv shank110.csv shank120.csv --speed-regression
    --distance 22.04 --distance 25.27 --distance 26.22 -o regression.json)
run(0 "" analyze shank.csv --model regression.json --json regression_applied.json)
expect_length_and_model(regression_applied.json 1.21 1.31 "speed regression" "the speed regression applied (truth 1.27 m)")
# Stored with the patient instead (schema 4) and applied by a later analyze of the same placement.
run(2 "no patient 'S1'" fit-model shank90.csv --distance 22 --workspace reg.passo --patient S1)
execute_process(COMMAND ${SQLITE3} ${WORK}/reg.passo
                        "INSERT INTO patient(pseudonym, created) VALUES('S1', '2026-12-14')" RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "sqlite3 could not add the patient")
endif()
run(0 "L = .* from 3 walks" fit-model shank90.csv shank110.csv shank120.csv --speed-regression
    --distance 22.04 --distance 25.27 --distance 26.22 --workspace reg.passo --patient S1)
run(0 "S1: speed regression L = 0\\.[0-9]+ V \\+ 0\\.[0-9]+ fitted .* on 73\\.53"
    analyze shank.csv --workspace reg.passo --patient S1 --json regression_stored.json)
expect_length_and_model(regression_stored.json 1.21 1.31 "speed regression" "the stored speed regression (truth 1.27 m)")
run(2 "three or more walks" fit-model shank90.csv shank110.csv --speed-regression --distance 22 -o r2.json)
run(2 "strides at different speeds" fit-model shank90.csv shank90.csv shank90.csv --speed-regression --distance 22
    -o r3.json)
run(2 "one calibration walk" fit-model shank90.csv shank110.csv --distance 22 -o r4.json)

if(NOT EXISTS ${TRIAL})
  message(STATUS "skipped: ${TRIAL} not found")
  return()
endif()

# mobgap's own table ("samples,acc_x..gyr_z", acc in g, gyr in deg/s, 100 Hz) imported through a mapping of
# its columns and units; its rows at 100 Hz.
run(2 "--gyr-unit: give the unit of the columns" import ${TRIAL} --acc acc_x,acc_y,acc_z --acc-unit g
    --gyr gyr_x,gyr_y,gyr_z --rate 100 -o refused.csv)
run(2 "TimeMeasure1_Test5_Trial1.csv:1: no column 'gyro_x' in the header" import ${TRIAL} --acc acc_x,acc_y,acc_z
    --acc-unit g --gyr gyro_x,gyro_y,gyro_z --gyr-unit deg/s --rate 100 -o refused.csv)
if(EXISTS ${WORK}/refused.csv)
  message(FATAL_ERROR "a refused import left a file")
endif()
run(0 "1246 samples, waist -> waist.csv"
    import ${TRIAL} --acc acc_x,acc_y,acc_z --acc-unit g --gyr gyr_x,gyr_y,gyr_z --gyr-unit deg/s
    --rate 100 --placement waist -o waist.csv)
file(STRINGS ${WORK}/waist.csv header LIMIT_COUNT 5)
file(STRINGS ${WORK}/waist.csv last REGEX "^12\\.45,")
if(NOT header MATCHES "sample_rate_hz: 100;# units: acc=g gyr=deg/s;# placement: waist" OR NOT last)
  message(FATAL_ERROR "the imported mobgap trial: ${header} ... ${last}")
endif()


run(0 "strides .* walking bouts" analyze waist.csv --sensor-height 0.964 --json a.json --csv a.csv --summary-csv s.csv)
file(READ ${WORK}/a.json json)
json_get(placement "${json}" placement)
json_get(cadence "${json}" summary cadence_steps_per_min)
json_get(strides "${json}" summary strides)
json_get(length "${json}" summary stride_length_m mean)
json_get(stance "${json}" summary stance_pct)
json_get(incline "${json}" summary incline_pct)
json_get(footFlat "${json}" strides 0 foot_flat_s)
json_get(toeOff "${json}" strides 0 toe_off_s)
json_get(side "${json}" strides 0 side)
json_get(rule "${json}" summary summary_rule)
if(NOT rule MATCHES "partial, turn, low_quality")
  message(FATAL_ERROR "waist summary rule: ${rule}")
endif()
json_get(trajectory "${json}" trajectory)
if(NOT placement STREQUAL "waist" OR cadence LESS 90 OR cadence GREATER 110 OR strides LESS 5)
  message(FATAL_ERROR "waist analysis: placement ${placement}, cadence ${cadence}, strides ${strides}")
endif()
if(length LESS 1.0 OR length GREATER 1.6)
  message(FATAL_ERROR "waist stride length ${length} m (the references: 1.17-1.26 m)")
endif()
foreach(absent stance incline footFlat toeOff trajectory)
  if(NOT ${absent} STREQUAL "ABSENT")
    message(FATAL_ERROR "a lower-back sensor cannot measure ${absent}, yet the JSON has it: ${${absent}}")
  endif()
endforeach()
if(NOT side MATCHES "^(left|right)$")
  message(FATAL_ERROR "stride 0 has side '${side}'")
endif()
# Left / right step times from the contacts' sides (WaistAnalysis.MobgapStepTimesBySide checks them against
# the cameras): HA001's straight walk, 0.59 / 0.61 s.
json_get(stepKey "${json}" symmetry 0 parameter)
json_get(stepLeft "${json}" symmetry 0 left)
json_get(stepRight "${json}" symmetry 0 right)
if(NOT stepKey STREQUAL "step_time_s" OR stepLeft LESS 0.5 OR stepLeft GREATER 0.7 OR stepRight LESS 0.5
   OR stepRight GREATER 0.7)
  message(FATAL_ERROR "waist step times by side: ${stepKey} ${stepLeft} / ${stepRight} s")
endif()
file(STRINGS ${WORK}/a.csv csv)
list(GET csv 0 header)
if(NOT header MATCHES "^index,side,start_s,end_s,heel_strike_s,toe_off_s,length_m")
  message(FATAL_ERROR "stride CSV header: ${header}")
endif()

# The personal constant: fit on this walk's known distance, applied: the mean stride scales by K / 1.185.
run(0 "K = (0\\.9|1\\.0)" fit-model waist.csv --sensor-height 0.964 --distance 5.12 -o model.json)
run(0 "" analyze waist.csv --sensor-height 0.964 --model model.json --json b.json)
file(READ ${WORK}/b.json personal)
json_get(personalLength "${personal}" summary stride_length_m mean)
if(NOT personalLength LESS length)
  message(FATAL_ERROR "the personal K did not change the lengths: ${personalLength} vs ${length}")
endif()
run(2 "this model is for waist, not thigh_left" analyze waist.csv --placement thigh_left --model model.json)

# Without the leg's measures there is no length (absent), and the run says why.
run(0 "warning: no stride length" analyze waist.csv --json c.json)
file(READ ${WORK}/c.json bare)
json_get(bareLength "${bare}" summary stride_length_m)
json_get(bareStrideLength "${bare}" strides 0 length_m)
if(NOT bareLength STREQUAL "ABSENT" OR NOT bareStrideLength STREQUAL "ABSENT")
  message(FATAL_ERROR "lengths without a leg length: ${bareLength} ${bareStrideLength}")
endif()
# The lower back's own report (cli_report.cmake checks its contents on a shank), or a clear refusal from a
# build without the report.
execute_process(COMMAND ${CLI} analyze waist.csv --pdf r.pdf WORKING_DIRECTORY ${WORK} RESULT_VARIABLE code
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(code EQUAL 0)
  file(READ ${WORK}/r.pdf head LIMIT 8)
  file(SIZE ${WORK}/r.pdf bytes)
  if(NOT head MATCHES "^%PDF" OR bytes LESS 10000)
    message(FATAL_ERROR "the lower back's report: ${bytes} bytes starting '${head}'")
  endif()
  if(PDFTOTEXT)  # the lower back says how many strides turned (a shank's report does not: cli_report.cmake)
    execute_process(COMMAND ${PDFTOTEXT} -layout r.pdf r.txt WORKING_DIRECTORY ${WORK})
    file(READ ${WORK}/r.txt text)
    if(NOT text MATCHES "[0-9]+ turning: the heading[ \n]+changed by more than 20 deg")
      message(FATAL_ERROR "the lower back's report does not say how many strides turned:\n${text}")
    endif()
    if(NOT text MATCHES "Step time \\(s\\) +0\\.[56][0-9] +0\\.[56][0-9]")
      message(FATAL_ERROR "the lower back's report has no left / right step times:\n${text}")
    endif()
  endif()
elseif(NOT code EQUAL 2 OR NOT err MATCHES "this passo-cli was built without the report" OR EXISTS ${WORK}/r.pdf)
  message(FATAL_ERROR "analyze --pdf on the lower back: exit ${code}\n${out}${err}")
endif()
run(2 "fit-model: a foot sensor" fit-model waist.csv --placement foot_left --distance 5 -o m.json)
# A foot analysis of the same file (a wrong placement) refuses rather than making strides up.
run(2 "" analyze waist.csv --placement foot_right)

# Stored with the patient: fit-model into the workspace (the record's height gives the leg), and a later
# analyze of the same patient and placement uses the record and the stored constant.
run(2 "no patient 'HA001'" fit-model waist.csv --distance 5.12 --workspace ws.passo --patient HA001)
execute_process(COMMAND ${SQLITE3} ${WORK}/ws.passo
                        "INSERT INTO patient(pseudonym, height_m, created) VALUES('HA001', 1.59, '2026-12-13')"
                RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "sqlite3 could not add the patient")
endif()
run(0 "K = " fit-model waist.csv --distance 5.12 --workspace ws.passo --patient HA001)
run(0 "HA001: K [0-9.]+ fitted .* on 5\\.12" analyze waist.csv --workspace ws.passo --patient HA001 --json d.json)
# Over the same walk, the fitted constant reproduces the distance: strides of about 2 x 5.12 m / 9 steps.
expect_length_and_model(d.json 1.0 1.3 "l = 0\\.84" "with the stored model")
run(2 "--workspace needs --patient" analyze waist.csv --workspace ws.passo)

# The patient moves to another clinic's workspace with their record and stored constant: the same analysis
# there. A second import of the same pseudonym is refused, a broken export changes nothing, and an export
# from a workspace that is not there creates none.
run(0 "HA001: 0 session\\(s\\) -> ha001.json" patient export --workspace ws.passo --patient HA001 -o ha001.json)
run(0 "HA001 imported into" patient import --workspace other.passo ha001.json)
run(0 "HA001: K [0-9.]+ fitted .* on 5\\.12" analyze waist.csv --workspace other.passo --patient HA001 --json e.json)
expect_length_and_model(e.json 1.0 1.3 "l = 0\\.84" "with the moved model")
run(2 "a patient 'HA001' is already in this workspace: nothing imported" patient import --workspace other.passo ha001.json)
file(WRITE ${WORK}/broken.json "{\"format\": \"passo-patient-export\", \"patient\": {\"pseudonym\": \"X1\"}}")
run(2 "broken.json: the patient export is malformed" patient import --workspace other.passo broken.json)
run(2 "no patient 'X1'" patient export --workspace other.passo --patient X1 -o x1.json)
run(2 "nowhere.passo: no workspace there" patient export --workspace nowhere.passo --patient HA001 -o y.json)
if(EXISTS ${WORK}/nowhere.passo OR EXISTS ${WORK}/x1.json OR EXISTS ${WORK}/y.json)
  message(FATAL_ERROR "a refused patient export left a file behind")
endif()
# The audit log says the patient came in (and the refused imports left no entry).
run(0 "3 audit entries -> audit.csv" audit --workspace other.passo -o audit.csv)
file(READ ${WORK}/audit.csv auditText)
if(NOT auditText MATCHES "^at,user,action,details\n" OR NOT auditText MATCHES "\"patient imported\",\"HA001\"")
  message(FATAL_ERROR "the audit log:\n${auditText}")
endif()
run(2 "nowhere.passo: no workspace there" audit --workspace nowhere.passo -o a2.csv)
