# passo-cli batch end to end: a small cohort in nested folders with one broken recording; the summary,
# the failure listed without stopping the batch, resuming, and shards that split the cohort exactly; a walk
# recorded with both feet, whose rows compare the two.
# -DCLI=passo-cli -DWORK=scratch folder
cmake_policy(SET CMP0007 NEW)  # empty summary cells stay list elements
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/cohort/site1 ${WORK}/cohort/site2)
include(${CMAKE_CURRENT_LIST_DIR}/run_cli.cmake)

run(0 "" simulate walk-100 -o cohort/site1/p01 --seed 11 --si)
run(0 "" simulate walk-110 -o cohort/site1/p02 --seed 12 --si)
run(0 "" simulate walk-90 -o cohort/site2/p03 --seed 13 --si)
run(0 "" simulate walk-120 -o cohort/site2/p04 --seed 14 --si)
file(GLOB truths ${WORK}/cohort/*/*.truth.json)
file(REMOVE ${truths})
file(WRITE ${WORK}/cohort/site2/p05.csv "time_s,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n0,0,0,9.8,0,0,0\n0.01,0,x,9.8,0,0,0\n")

function(summary_rows out_var file)
  file(STRINGS ${file} rows)
  list(REMOVE_AT rows 0)
  set(${out_var} "${rows}" PARENT_SCOPE)
endfunction()

# The broken recording is listed with its reason; the others are analysed; exit 2 says one failed.
run(2 "5 recordings: 4 analysed, 0 skipped \\(analysed before\\), 1 failed.*failed: .*p05.csv:3:3: not a number: 'x'"
    batch cohort --out results --jobs 2)
summary_rows(rows ${WORK}/results/cohort_summary.csv)
list(LENGTH rows count)
if(NOT count EQUAL 5)
  message(FATAL_ERROR "cohort_summary.csv has ${count} rows, expected 5")
endif()
list(GET rows 0 first)
list(GET rows 4 last)
# Seed's cadence 100 steps/min = 50 strides/min; stride length 1.27 m (the simulated truth).
if(NOT first MATCHES "^\"site1/p01.csv\",analysed,\"\",18,20,[0-9.]+,[0-9.]+,(49\\.9|50\\.0)[0-9]*,1\\.2(6|7)")
  message(FATAL_ERROR "unexpected summary row: ${first}")
endif()
if(NOT last MATCHES "^\"site2/p05.csv\",failed,\".*not a number: 'x'\",,")
  message(FATAL_ERROR "unexpected failure row: ${last}")
endif()
foreach(name site1/p01 site1/p02 site2/p03 site2/p04)
  if(NOT EXISTS ${WORK}/results/${name}.json OR NOT EXISTS ${WORK}/results/${name}.strides.csv)
    message(FATAL_ERROR "batch did not write results/${name}.json and .strides.csv")
  endif()
endforeach()

# Resuming: nothing analysed twice; a recording that changed is analysed again.
run(2 "4 skipped" batch cohort --out results --jobs 2)
file(TOUCH ${WORK}/cohort/site1/p02.csv)
run(2 "1 analysed, 3 skipped" batch cohort --out results --jobs 2)
run(2 "4 analysed, 0 skipped" batch cohort --out results --jobs 1 --force)

# Shards: 1/2 and 2/2 together are the cohort, each recording in exactly one.
run(2 "" batch cohort --out shards --shard 1/2)
run(0 "" batch cohort --out shards --shard 2/2)
summary_rows(shard1 ${WORK}/shards/cohort_summary.shard-1-of-2.csv)
summary_rows(shard2 ${WORK}/shards/cohort_summary.shard-2-of-2.csv)
list(LENGTH shard1 n1)
list(LENGTH shard2 n2)
if(NOT n1 EQUAL 3 OR NOT n2 EQUAL 2)
  message(FATAL_ERROR "shards of 5 recordings hold ${n1} and ${n2}, expected 3 and 2")
endif()
run(2 "passo-cli: --shard '0/2': expected i/N" batch cohort --out shards --shard 0/2)
run(2 "passo-cli: nowhere: not a folder" batch nowhere --out results)

# A walk recorded with both feet at once (<time>-foot_left.csv beside <time>-foot_right.csv, the names the
# recorder gives a two-sensor session) is analysed as analyze --other-foot: each foot's row has the left /
# right comparison, step time and double support included. Simulated truth: steps of 0.6 s, the two feet
# the same (symmetry index 0), double support 20 % of the cycle from the simulator's phase timing.
file(MAKE_DIRECTORY ${WORK}/pair/lab)
run(0 "" simulate walk-100 -o pair/lab/20261215-101500-foot_right --seed 21 --si)
run(0 "" simulate left-walk-100 -o pair/lab/20261215-101500-foot_left --seed 22 --si)
run(0 "" simulate walk-90 -o pair/lab/p06 --seed 23 --si)
file(GLOB truths ${WORK}/pair/lab/*.truth.json)
file(REMOVE ${truths})
run(0 "3 recordings: 3 analysed" batch pair --out paired --jobs 2)

# The value of column `name` in a summary row (no cell of these rows holds a comma).
function(csv_cell out_var header row name)
  string(REPLACE "," ";" names "${header}")
  string(REPLACE "," ";" cells "${row}")
  list(FIND names ${name} at)
  if(at LESS 0)
    message(FATAL_ERROR "cohort_summary.csv has no column ${name}")
  endif()
  list(GET cells ${at} value)
  set(${out_var} "${value}" PARENT_SCOPE)
endfunction()

file(STRINGS ${WORK}/paired/cohort_summary.csv lines)
list(GET lines 0 header)
foreach(row IN ITEMS 1 2)
  list(GET lines ${row} line)
  csv_cell(left "${header}" "${line}" step_time_s_left)
  csv_cell(right "${header}" "${line}" step_time_s_right)
  csv_cell(index "${header}" "${line}" step_time_si_pct)
  csv_cell(support "${header}" "${line}" double_support_pct_left)
  csv_cell(lengthIndex "${header}" "${line}" stride_length_si_pct)
  if(NOT left MATCHES "^0\\.(59[5-9]|60[0-5])" OR NOT right MATCHES "^0\\.(59[5-9]|60[0-5])"
     OR NOT index MATCHES "^-?0\\.[0-9]" OR NOT support MATCHES "^(19\\.[5-9]|20\\.[0-4])"
     OR NOT lengthIndex MATCHES "^-?0\\.[0-4]")
    message(FATAL_ERROR "two feet's row: step times ${left} / ${right} s (truth 0.6), index ${index} %, "
                        "double support ${support} % (truth 20), stride length index ${lengthIndex} %\n${line}")
  endif()
endforeach()
list(GET lines 3 single)
csv_cell(alone "${header}" "${single}" step_time_s_left)
if(NOT single MATCHES "^\"lab/p06.csv\",analysed" OR NOT alone STREQUAL "")
  message(FATAL_ERROR "a one-foot recording has a left / right comparison: ${single}")
endif()

# Resuming: the other foot's recording changed, so both feet are analysed again.
file(TOUCH ${WORK}/pair/lab/20261215-101500-foot_left.csv)
run(0 "2 analysed, 1 skipped" batch pair --out paired)
# An other foot that is not one (its header names the right foot too): that foot is analysed alone, and
# says why; its own row is analysed as the right foot it says it is.
file(READ ${WORK}/pair/lab/20261215-101500-foot_left.csv text)
string(REPLACE "# placement: foot_left" "# placement: foot_right" text "${text}")
file(WRITE ${WORK}/pair/lab/20261215-101500-foot_left.csv "${text}")
run(0 "foot_right.csv: analysed \\(20 strides \\(18 in the summary\\), [0-9.]+ m; analysed without the other foot: .*foot_left.csv: --other-foot: the file is a foot_right recording"
    batch pair --out paired)
file(STRINGS ${WORK}/paired/cohort_summary.csv lines)
list(GET lines 2 right)
if(NOT right MATCHES "^\"lab/20261215-101500-foot_right.csv\",analysed,\"analysed without the other foot: [^\"]+\",")
  message(FATAL_ERROR "the summary row of a foot analysed alone does not say why: ${right}")
endif()
