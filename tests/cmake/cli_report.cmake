# passo-cli analyze --pdf --csv --summary-csv on a simulated walk: the PDF renders (pdftoppm), has its
# pages and embedded fonts, and shows the JSON's numbers; the CSV has one row per stride.
# -DCLI=passo-cli -DWORK=scratch -DPDFTOPPM=... -DPDFTOTEXT=... -DPDFFONTS=... -DSQLITE3=...
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
include(${CMAKE_CURRENT_LIST_DIR}/run_cli.cmake)

run(0 "" simulate walk-110 -o walk --seed 8 --si)
run(0 "20 strides" analyze walk.csv --json walk.json --csv strides.csv --summary-csv summary.csv --pdf report.pdf
    --patient P-0042 --age 45 --sex female --protocol "10 m walk" --clinician "A. Rossi")

# Renders `pdf` to PNGs named `prefix`-N.png: a report has at least 2 pages. The pages' paths in `out`.
function(render_pages pdf prefix out)
  execute_process(COMMAND ${PDFTOPPM} -r 40 -png ${pdf} ${prefix} WORKING_DIRECTORY ${WORK} RESULT_VARIABLE code)
  file(GLOB pages ${WORK}/${prefix}-*.png)
  list(LENGTH pages count)
  if(NOT code EQUAL 0 OR count LESS 2)
    message(FATAL_ERROR "${pdf}: pdftoppm exit ${code}, ${count} pages (a report has at least 2)")
  endif()
  set(${out} "${pages}" PARENT_SCOPE)
endfunction()

# Rendered: every page becomes a PNG that is not blank.
render_pages(report.pdf page pages)
foreach(page ${pages})
  file(SIZE ${page} bytes)
  if(bytes LESS 4000)
    message(FATAL_ERROR "${page} is ${bytes} bytes: a blank page?")
  endif()
endforeach()
execute_process(COMMAND ${PDFFONTS} report.pdf WORKING_DIRECTORY ${WORK} OUTPUT_VARIABLE fonts)
if(NOT fonts MATCHES "TrueType" OR fonts MATCHES "TrueType +[A-Za-z-]+ +no")
  message(FATAL_ERROR "fonts not embedded:\n${fonts}")
endif()

# The PDF's numbers are the JSON's, rounded as displayed.
function(rounded value decimals out)  # positive values; half up
  string(REGEX MATCH "^([0-9]+)\\.?([0-9]*)" _ "${value}")
  set(whole ${CMAKE_MATCH_1})
  set(fraction "${CMAKE_MATCH_2}000000")
  math(EXPR keep "${decimals} + 1")
  string(SUBSTRING "${fraction}" 0 ${keep} digits)
  string(REGEX REPLACE "^0+([0-9])" "\\1" digits "${digits}")
  math(EXPR scale "1")
  foreach(i RANGE 1 ${decimals})
    math(EXPR scale "${scale} * 10")
  endforeach()
  math(EXPR scaled "(${whole} * ${scale} * 10 + ${digits} + 5) / 10")
  math(EXPR int "${scaled} / ${scale}")
  math(EXPR frac "${scaled} % ${scale} + ${scale}")
  string(SUBSTRING "${frac}" 1 -1 frac)
  set(${out} "${int}.${frac}" PARENT_SCOPE)
endfunction()
execute_process(COMMAND ${PDFTOTEXT} -layout report.pdf report.txt WORKING_DIRECTORY ${WORK})
file(READ ${WORK}/report.txt text)
file(READ ${WORK}/walk.json json)
# The 10 m walk's own result: walk-110's 1.33 m strides in 1.09 s are 1.22 m/s.
if(NOT text MATCHES "Test result +1\\.2[12] m/s, speed over the middle 10 m \\(10 m in 8\\.[0-9]+ s; 26\\.[0-9] m walked\\)")
  message(FATAL_ERROR "the report lacks the 10 m walk's speed (1.22 m/s):\n${text}")
endif()
# The report shows each summary mean of the JSON, rounded as displayed, after its label.
function(expect_means text json report)
  foreach(check ${ARGN})
    string(REPLACE ":" ";" check "${check}")
    list(GET check 0 key)
    list(GET check 1 decimals)
    list(GET check 2 label)
    string(JSON mean GET "${json}" summary ${key} mean)
    rounded(${mean} ${decimals} shown)
    string(REPLACE "." "\\." pattern "${shown}")
    if(NOT text MATCHES "${label} +${pattern}")
      message(FATAL_ERROR "${report} does not show ${key} = ${shown} (JSON ${mean}) after '${label}'")
    endif()
  endforeach()
endfunction()
expect_means("${text}" "${json}" "the PDF" "speed_mps:2:Speed \\(m/s\\)" "stride_length_m:2:Stride length \\(m\\)"
             "stride_time_s:2:Stride time \\(s\\)" "stance_pct:1:Stance \\(%\\)")
string(JSON cadence GET "${json}" summary cadence_strides_per_min)
rounded(${cadence} 1 shown)
if(NOT text MATCHES "Cadence \\(strides/min\\) +${shown}")
  message(FATAL_ERROR "the PDF does not show cadence ${shown} (JSON ${cadence})")
endif()
foreach(expected "P-0042" "45 years, female" "10 m walk" "Page 1 of" "Stride table" "Bohannon 1997" "Reviewed by")
  if(NOT text MATCHES "${expected}")
    message(FATAL_ERROR "the PDF lacks '${expected}'")
  endif()
endforeach()

# CSV: one row per stride; the summary CSV: a header and one row.
string(JSON strides LENGTH "${json}" strides)
file(STRINGS ${WORK}/strides.csv rows)
list(LENGTH rows count)
math(EXPR expected "${strides} + 1")
if(NOT count EQUAL expected)
  message(FATAL_ERROR "strides.csv has ${count} lines, expected ${expected}")
endif()
file(STRINGS ${WORK}/summary.csv summary)
list(LENGTH summary count)
list(GET summary 0 header)
if(NOT count EQUAL 2 OR NOT header MATCHES "^strides,strides_found,distance_m")
  message(FATAL_ERROR "summary.csv: ${summary}")
endif()

# The JSON has the protocol's own result, the one the report prints.
string(JSON unit GET "${json}" protocol_result unit)
string(JSON speed GET "${json}" protocol_result value)
rounded(${speed} 2 shown)
if(NOT unit STREQUAL "m/s" OR NOT text MATCHES "Test result +${shown} m/s")
  message(FATAL_ERROR "the JSON's 10 m walk result (${speed} ${unit}) is not the report's")
endif()

# Timed Up and Go: timed between the clinician's way-points, the Recording page's notes in the file.
file(READ ${WORK}/walk.csv recording)
file(WRITE ${WORK}/tug.csv "${recording}# note: waypoint 1 at device time 1.500 s\n# note: waypoint 2 at device time 14.800 s\n")
run(0 "20 strides" analyze tug.csv --protocol "Timed Up and Go" --json tug.json)
file(READ ${WORK}/tug.json tug)
string(JSON tugSeconds GET "${tug}" protocol_result value)
string(JSON tugUnit GET "${tug}" protocol_result unit)
if(NOT tugUnit STREQUAL "s" OR tugSeconds LESS 13.299 OR tugSeconds GREATER 13.301)
  message(FATAL_ERROR "Timed Up and Go: ${tugSeconds} ${tugUnit}, expected 13.3 s between the way-points")
endif()
run(0 "20 strides" analyze walk.csv --protocol "Timed Up and Go" --json untimed.json)
file(READ ${WORK}/untimed.json untimed)
string(JSON why GET "${untimed}" protocol_result not_measured)
if(NOT why MATCHES "0 marked")
  message(FATAL_ERROR "Timed Up and Go without way-points: '${why}'")
endif()

# A simulated Timed Up and Go (3 m out, 180 degrees, back, a turn to sit), the way-points 1.5 s before the
# first stride and 2 s after the last: the instrumented test's named phases in the JSON, adding up to the
# test's time (ProtocolOutcome.TimedUpAndGoPhasesFromTheFoot checks the sum), and in the report.
run(0 "" simulate tug -o tugwalk --seed 8 --si)
file(READ ${WORK}/tugwalk.csv recording)
file(WRITE ${WORK}/tug-phases.csv "${recording}# note: waypoint 1 at device time 2.500 s\n# note: waypoint 2 at device time 20.500 s\n")
run(0 "11 strides" analyze tug-phases.csv --protocol "Timed Up and Go" --json tug-phases.json --pdf tug-phases.pdf)
file(READ ${WORK}/tug-phases.json tug)
string(JSON phaseCount LENGTH "${tug}" protocol_result phases)
string(JSON turnDeg GET "${tug}" protocol_result turn_deg)
set(names "")
math(EXPR last "${phaseCount} - 1")
foreach(k RANGE ${last})
  string(JSON name GET "${tug}" protocol_result phases ${k} phase)
  list(APPEND names ${name})
endforeach()
if(NOT names STREQUAL "rise;walk_out;turn;walk_back;turn_and_sit" OR turnDeg LESS 170 OR turnDeg GREATER 190)
  message(FATAL_ERROR "Timed Up and Go phases: '${names}', turn ${turnDeg} deg")
endif()
execute_process(COMMAND ${PDFTOTEXT} -layout tug-phases.pdf - WORKING_DIRECTORY ${WORK} OUTPUT_VARIABLE tugText)
string(REGEX REPLACE "[ \n]+" " " tugText "${tugText}")
if(NOT tugText MATCHES "rise [0-9.]+ s · walk out [0-9.]+ s · turn [0-9.]+ s \\(18[0-9]°\\)")
  message(FATAL_ERROR "the report's Timed Up and Go result has no named phases:\n${tugText}")
endif()

# Both feet (--other-foot): the slower walk-90 (1.16 m strides) as the left foot beside walk-110's right
# (1.33 m): the other foot's summary and the symmetry index, SI = (L - R) / ((L + R) / 2) = -13.7 %, in the
# JSON and under the report's summary. A file of the same foot is refused.
run(0 "" simulate walk-90 -o left --seed 9 --si)
file(READ ${WORK}/left.csv recording)
string(REPLACE "# placement: foot_right" "# placement: foot_left" recording "${recording}")
file(WRITE ${WORK}/left.csv "${recording}")
run(0 "20 strides" analyze walk.csv --other-foot left.csv --json both.json --pdf both.pdf)
file(READ ${WORK}/both.json both)
string(JSON placement GET "${both}" other_foot placement)
string(JSON otherLength GET "${both}" other_foot summary stride_length_m mean)
string(JSON key GET "${both}" symmetry 0 parameter)
string(JSON left GET "${both}" symmetry 0 left)
string(JSON right GET "${both}" symmetry 0 right)
string(JSON index GET "${both}" symmetry 0 index_pct)
if(NOT placement STREQUAL "foot_left" OR NOT key STREQUAL "stride_length_m" OR NOT left EQUAL otherLength
   OR left LESS 1.15 OR left GREATER 1.17 OR right LESS 1.32 OR right GREATER 1.34 OR index LESS -14.5
   OR index GREATER -13.0)
  message(FATAL_ERROR "both feet: ${placement}, ${key} ${left} / ${right}, SI ${index} (expected foot_left, "
                      "1.16 / 1.33 m, SI -13.7 %)")
endif()
execute_process(COMMAND ${PDFTOTEXT} -layout both.pdf both.txt WORKING_DIRECTORY ${WORK})
file(READ ${WORK}/both.txt text)
if(NOT text MATCHES "Left / right +Left +Right +Symmetry index \\(%\\)" OR
   NOT text MATCHES "Stride length \\(m\\) +1\\.16 +1\\.33 +-1[34]\\.[0-9]" OR
   NOT text MATCHES "Symmetry index \\(Robinson et al. 1987\\)")
  message(FATAL_ERROR "the report lacks the left-right table:\n${text}")
endif()
if(NOT text MATCHES "Other foot +left\\.csv [^\n]+ in the left / right comparison")
  message(FATAL_ERROR "the report's header does not name the other foot's recording:\n${text}")
endif()
# The two walks do not keep one rhythm on their one clock: no step time, and the JSON and the report say why.
string(JSON otherWarning ERROR_VARIABLE noWarning GET "${both}" other_foot warnings 0)
string(REGEX REPLACE "[ \n]+" " " flowing "${text}")
if(NOT otherWarning MATCHES "^no step time or double support: on one clock the two feet do not keep one rhythm"
   OR NOT flowing MATCHES "No step time or double support: on one clock the two feet do not keep one rhythm")
  message(FATAL_ERROR "two walks side by side: the missing step time is not explained (${otherWarning}):\n${text}")
endif()
# Both feet of one walk: walk-110's right foot and left-walk-110's left foot, landing half a stride later on
# the same clock. Step time (a stride of 1.09 s: 0.545 s a step) and double support (toe-off at 60 % of
# the stride: 20 %), left and right, in the JSON's symmetry and the report's table.
run(0 "" simulate left-walk-110 -o leftwalk --seed 10 --si)
run(0 "20 strides" analyze walk.csv --other-foot leftwalk.csv --json walked.json --pdf walked.pdf)
file(READ ${WORK}/walked.json walked)
string(JSON items LENGTH "${walked}" symmetry)
set(found "")
math(EXPR last "${items} - 1")
foreach(i RANGE ${last})
  string(JSON key GET "${walked}" symmetry ${i} parameter)
  string(JSON left GET "${walked}" symmetry ${i} left)
  string(JSON right GET "${walked}" symmetry ${i} right)
  if(key STREQUAL "step_time_s" AND left GREATER 0.54 AND left LESS 0.55 AND right GREATER 0.54 AND right LESS 0.55)
    list(APPEND found ${key})
  elseif(key STREQUAL "double_support_pct" AND left GREATER 19 AND left LESS 21 AND right GREATER 19 AND right LESS 21)
    list(APPEND found ${key})
  endif()
endforeach()
string(JSON walkedWarnings GET "${walked}" other_foot warnings)
if(NOT found STREQUAL "step_time_s;double_support_pct" OR NOT walkedWarnings STREQUAL "[]")
  message(FATAL_ERROR "both feet of one walk: step time and double support not found as expected (${found}):\n"
                      "${walked}")
endif()
execute_process(COMMAND ${PDFTOTEXT} -layout walked.pdf walked.txt WORKING_DIRECTORY ${WORK})
file(READ ${WORK}/walked.txt text)
if(NOT text MATCHES "Step time \\(s\\) +0\\.5[45] +0\\.5[45]" OR NOT text MATCHES "Double support \\(%\\) +(19|20)\\.[0-9]")
  message(FATAL_ERROR "the report lacks step time and double support:\n${text}")
endif()
if(NOT text MATCHES "Stride length and speed, both feet \\(the left foot's as triangles\\)")
  message(FATAL_ERROR "the report's plot over the walk does not show both feet:\n${text}")
endif()
# A crowded first page (both feet's comparison, the test's result and the normal ranges for an age and
# sex): the strides, flags and warnings go to page 2 rather than into the signature block, and the plots
# follow them there (they had a page of their own: three lines on it, and a fourth page).
run(0 "20 strides" analyze walk.csv --other-foot leftwalk.csv --age 60 --sex male --protocol "10 m walk"
    --pdf crowded.pdf)
execute_process(COMMAND ${PDFTOTEXT} -layout -f 1 -l 1 crowded.pdf crowded1.txt WORKING_DIRECTORY ${WORK})
execute_process(COMMAND ${PDFTOTEXT} -layout -f 2 -l 2 crowded.pdf crowded2.txt WORKING_DIRECTORY ${WORK})
file(READ ${WORK}/crowded1.txt first)
file(READ ${WORK}/crowded2.txt second)
# (pdftotext writes the "fl" of "flags" as its ligature.)
if(NOT first MATCHES "and warnings: on page 2\\.[^\n]*\n.*Clinical interpretation.*Page 1 of 3"
   OR first MATCHES "strides found" OR NOT second MATCHES "^[ \n]*Strides, [^\n]*and warnings *\n+ *20 strides found"
   OR NOT second MATCHES "No warnings\\.[ \n]*Gait phases and gait cycle.*Page 2 of 3")
  message(FATAL_ERROR "the crowded report's first pages:\n${first}\n----\n${second}")
endif()

# The other foot's own sensor and calibration: walk-90 in raw counts from unit 9, calibrated by its own
# simulated session. Through it the left strides are walk-90's 1.16 m; through the nominal gains they are
# 1.8 % short.
run(0 "" simulate ferraris -o unit9 --seed 9)
run(0 "six-position" calibrate accel unit9.csv -o unit9.json)
run(0 "rotations" calibrate gyro unit9.csv -o unit9.json)
run(0 "" simulate walk-90 -o left9 --seed 9)
file(READ ${WORK}/left9.csv recording)
string(REPLACE "# placement: foot_right" "# placement: foot_left" recording "${recording}")
file(WRITE ${WORK}/left9.csv "${recording}")
run(0 "20 strides" analyze walk.csv --other-foot left9.csv --other-calibration unit9.json --json calibrated.json)
run(0 "20 strides" analyze walk.csv --other-foot left9.csv --json nominal.json)
file(READ ${WORK}/calibrated.json calibrated)
file(READ ${WORK}/nominal.json nominal)
string(JSON withCalibration GET "${calibrated}" other_foot summary stride_length_m mean)
string(JSON withNominal GET "${nominal}" other_foot summary stride_length_m mean)
if(withCalibration LESS 1.154 OR withCalibration GREATER 1.166 OR NOT withNominal LESS 1.15)
  message(FATAL_ERROR "the other foot's calibration: ${withCalibration} m with it, ${withNominal} m without "
                      "(walk-90: 1.16 m)")
endif()
# The report in the clinic's language: the same numbers under the translated labels (the JSON keeps the
# interface's keys). Without --calibration the workspace's calibration of the recording's unit is applied,
# and the report says so (it once said "nominal gains (no calibration file)" whatever was applied).
run(0 "" analyze left9.csv --workspace ws.passo --json left9-nominal.json)  # creates the workspace
execute_process(COMMAND ${SQLITE3} ws.passo "INSERT INTO calibration(device, created, calibration_json) VALUES('passo-sim-unit-9', '2026-12-14T09:00:00Z', readfile('unit9.json'))"
                WORKING_DIRECTORY ${WORK} RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "sqlite3 could not store unit 9's calibration")
endif()
foreach(case "it:Velocità \\(m/s\\):Lunghezza del ciclo \\(m\\):la calibrazione di passo-sim-unit-9 salvata nell'archivio \\(20[0-9][0-9]-[01][0-9]-[0-3][0-9]\\)"
             "de:Geschwindigkeit \\(m/s\\):Doppelschrittlänge \\(m\\):die im Arbeitsbereich gespeicherte Kalibrierung von passo-sim-unit-9 \\(20[0-9][0-9]-[01][0-9]-[0-3][0-9]\\)")
  string(REPLACE ":" ";" case "${case}")
  list(GET case 0 lang)
  list(GET case 1 speedLabel)
  list(GET case 2 lengthLabel)
  list(GET case 3 calibrationLine)
  run(0 "20 strides" analyze left9.csv --workspace ws.passo --json left9-${lang}.json --pdf left9-${lang}.pdf
      --language ${lang})
  execute_process(COMMAND ${PDFTOTEXT} -layout left9-${lang}.pdf left9-${lang}.txt WORKING_DIRECTORY ${WORK})
  file(READ ${WORK}/left9-${lang}.txt text)
  file(READ ${WORK}/left9-${lang}.json json)
  expect_means("${text}" "${json}" "the ${lang} report" "speed_mps:2:${speedLabel}" "stride_length_m:2:${lengthLabel}")
  string(REGEX REPLACE "[ \n]+" " " oneLine "${text}")
  if(NOT oneLine MATCHES "${calibrationLine}" OR text MATCHES "Stride length|nominal gains")
    message(FATAL_ERROR "the ${lang} report's calibration or labels:\n${text}")
  endif()
  # The core's warnings in the report's language too: unit 9's calibration has no magnetometer block.
  set(magnetometerWarning "il magnetometro non è calibrato")
  if(lang STREQUAL "de")
    set(magnetometerWarning "das Magnetometer ist nicht kalibriert")
  endif()
  if(NOT oneLine MATCHES "${magnetometerWarning}" OR oneLine MATCHES "the magnetometer has no calibration")
    message(FATAL_ERROR "the ${lang} report's warnings are not in ${lang}:\n${text}")
  endif()
endforeach()
string(JSON calibratedLength GET "${json}" summary stride_length_m mean)
if(calibratedLength LESS 1.154 OR calibratedLength GREATER 1.166)
  message(FATAL_ERROR "through the workspace's calibration of unit 9 walk-90 is ${calibratedLength} m (1.16 m)")
endif()
# With --workspace and --patient the report ends with the patient's visits, as Review's does: the stored
# one (walk-90, 2026-11-01: 0.87 m/s, 1.16 m, 1.33 s) and this walk by its date (walk-110: 1.22 m/s, 1.33 m,
# 1.09 s), said to be stored nowhere.
run(0 "" simulate walk-90 -o visit90 --seed 9 --si)
run(0 "20 strides" analyze visit90.csv --json visit90.json)
run(0 "" analyze walk.csv --workspace visits.passo --json visits-create.json)  # creates the workspace
execute_process(COMMAND ${SQLITE3} visits.passo
                        "INSERT INTO patient(pseudonym, created) VALUES('P-0500', '2026-11-01'); INSERT INTO session(patient_id, date, protocol, placement) VALUES((SELECT id FROM patient WHERE pseudonym = 'P-0500'), '2026-11-01T10:00:00Z', '10 m walk', 'foot_right'); INSERT INTO analysis(session_id, algorithm_version, created, result_json) VALUES((SELECT max(id) FROM session), '0.4.1', '2026-11-01T10:05:00Z', readfile('visit90.json'))"
                WORKING_DIRECTORY ${WORK} RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "sqlite3 could not store the earlier visit")
endif()
run(0 "20 strides" analyze walk.csv --workspace visits.passo --patient P-0500 --protocol "10 m walk" --pdf visits.pdf)
execute_process(COMMAND ${PDFTOTEXT} -layout visits.pdf visits.txt WORKING_DIRECTORY ${WORK})
file(READ ${WORK}/visits.txt text)
string(REGEX REPLACE "[ \n]+" " " oneLine "${text}")
if(NOT text MATCHES "The patient's visits"
   OR NOT text MATCHES "2026-11-01 +10 m walk +0\\.87 +1\\.16 +1\\.33 +45\\.0[^\n]*\n20[0-9][0-9]-[01][0-9]-[0-3][0-9] +10 m walk +1\\.2[12] +1\\.33 +1\\.09"
   OR NOT oneLine MATCHES "This report's walk is not one of the workspace's sessions: it is stored nowhere")
  message(FATAL_ERROR "the patient's visits are not the report's last page:\n${text}")
endif()
# A patient the workspace does not have: the report without the visits, and a warning saying why.
run(0 "no page of visits: .*no patient 'P-0999'" analyze walk.csv --workspace visits.passo --patient P-0999
    --pdf nobody.pdf)
execute_process(COMMAND ${PDFTOTEXT} -layout nobody.pdf nobody.txt WORKING_DIRECTORY ${WORK})
file(READ ${WORK}/nobody.txt text)
if(text MATCHES "The patient's visits" OR NOT text MATCHES "P-0999")
  message(FATAL_ERROR "a patient the workspace does not have: no visits page, the header's patient:\n${text}")
endif()

# The clinician's interpretation in its box, between the heading and the signature line.
run(0 "20 strides" analyze walk.csv --pdf interpreted.pdf --clinician "A. Rossi"
    --interpretation "Symmetric gait at a normal speed for age.")
execute_process(COMMAND ${PDFTOTEXT} -layout -f 1 -l 1 interpreted.pdf interpreted.txt WORKING_DIRECTORY ${WORK})
file(READ ${WORK}/interpreted.txt text)
if(NOT text MATCHES "Clinical interpretation[ \n]+Symmetric gait at a normal speed for age\\.[ \n]+Reviewed by")
  message(FATAL_ERROR "the interpretation is not in its box:\n${text}")
endif()
run(2 "--interpretation needs --pdf" analyze walk.csv --interpretation "Normal." --json normal.json)
run(2 "--language: fr not in" analyze left9.csv --pdf fr.pdf --language fr)
run(2 "--language needs --pdf" analyze left9.csv --language it --json it.json)
if(EXISTS ${WORK}/fr.pdf OR EXISTS ${WORK}/it.json OR EXISTS ${WORK}/normal.json)
  message(FATAL_ERROR "a refused --language wrote its outputs")
endif()

run(2 "--other-calibration needs --other-foot" analyze walk.csv --other-calibration unit9.json)
run(2 "the file is a foot_right recording; the other foot's \\(foot_left\\) is needed" analyze walk.csv
    --other-foot walk.csv --json same.json)
if(EXISTS ${WORK}/same.json)
  message(FATAL_ERROR "a refused comparison wrote same.json")
endif()

# A report needs both age and sex for its bands; refused output leaves no file.
run(2 "--age needs --sex" analyze walk.csv --pdf refused.pdf --age 45)
if(EXISTS ${WORK}/refused.pdf)
  message(FATAL_ERROR "a refused analysis wrote refused.pdf")
endif()

# The other placements' report: a simulated shank. Its summary is the JSON's (cadence in steps/min), its
# table has the shank's final contacts, and without a leg length or height no length is shown at all.
run(0 "shank.csv" simulate shank-walk-100 -o shank --seed 8 --si)
run(0 "strides" analyze shank.csv --placement shank_right --height 1.75 --json shank.json --pdf shank.pdf
    --patient P-0042 --age 45 --sex female)
render_pages(shank.pdf shank pages)
execute_process(COMMAND ${PDFTOTEXT} -layout shank.pdf shank.txt WORKING_DIRECTORY ${WORK})
file(READ ${WORK}/shank.txt text)
file(READ ${WORK}/shank.json json)
expect_means("${text}" "${json}" "the shank report" "stride_length_m:2:Stride length \\(m\\)"
             "stride_time_s:2:Stride time \\(s\\)" "speed_mps:2:Speed \\(m/s\\)")
string(JSON cadence GET "${json}" summary cadence_steps_per_min)
rounded(${cadence} 1 shown)
if(NOT text MATCHES "Cadence \\(steps/min\\) +${shown}")
  message(FATAL_ERROR "the shank report does not show cadence ${shown} steps/min (JSON ${cadence})")
endif()
# The contacts' headings may wrap ("Initial" above "contact (s)").
foreach(expected "Sensor placement +right shank" "Final contact" "Initial[ \n]+(contact|Final)" "Gait events: sagittal angular rate" "Stride table"
                 "Reviewed by" "Page 2 of")
  if(NOT text MATCHES "${expected}")
    message(FATAL_ERROR "the shank report lacks '${expected}'")
  endif()
endforeach()
if(text MATCHES "turning")  # a shank swinging about one axis cannot tell a turn
  message(FATAL_ERROR "the shank report counts turning strides")
endif()
run(0 "strides" analyze shank.csv --placement shank_right --pdf shank_nolength.pdf --json shank_nolength.json
    --protocol "10 m walk")
execute_process(COMMAND ${PDFTOTEXT} -layout shank_nolength.pdf shank_nolength.txt WORKING_DIRECTORY ${WORK})
file(READ ${WORK}/shank_nolength.txt text)
if(text MATCHES "Stride length \\(m\\)" OR NOT text MATCHES "Stride length: not estimated")
  message(FATAL_ERROR "without a leg length the shank report must show no length, and say why:\n${text}")
endif()
# Nor a 10 m walk speed: the JSON says why it was not measured, as the report's header does.
file(READ ${WORK}/shank_nolength.json json)
string(JSON why GET "${json}" protocol_result not_measured)
if(NOT why MATCHES "needs stride lengths" OR NOT text MATCHES "Test result +not measured: the 10 m walk's result needs")
  message(FATAL_ERROR "a 10 m walk without stride lengths: JSON '${why}'\n${text}")
endif()
