# passo-cli import, end to end on real exports (../shared/data/vendor-exports): a sensor of an APDM
# Mobility Lab export becomes a Passo recording that analyze reads (a pendulum lying still: refused as a
# walk, with the reason); an export of several sensors asks which; an Xsens export that does not say its
# rate asks for it. -DCLI=passo-cli -DEXPORTS=vendor-exports folder -DWORK=scratch folder
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
include(${CMAKE_CURRENT_LIST_DIR}/run_cli.cmake)
if(NOT EXISTS ${EXPORTS}/APDM/imuData01.csv)  # as the other tests on ../shared/data: skipped without it
  message(STATUS "skipped: ${EXPORTS} not found")
  return()
endif()

run(2 "holds 4 sensors \\('Static', 'Upper', 'Middle', 'Lower'\\): choose one with --sensor"
    import ${EXPORTS}/APDM/imuData01.csv -o static.csv)
if(EXISTS ${WORK}/static.csv)
  message(FATAL_ERROR "a refused import left a file")
endif()
run(0 "'Static': 1024 samples \\(no placement: give --placement\\) -> static.csv"
    import ${EXPORTS}/APDM/imuData01.csv --sensor Static -o static.csv)
file(STRINGS ${WORK}/static.csv header LIMIT_COUNT 4)
if(NOT header MATCHES "sample_rate_hz: 128" OR NOT header MATCHES "source: APDM Mobility Lab export")
  message(FATAL_ERROR "static.csv header: ${header}")
endif()
run(2 "no walking found" analyze static.csv --placement foot_left)
# The vendor's orientation, barometer and temperature stay as extra columns; the BIDS export gives the
# orientation as its ORNT channels.
file(STRINGS ${WORK}/static.csv columns REGEX "^time_s,")
if(NOT columns MATCHES ",orientation_w,orientation_x,orientation_y,orientation_z,temperature_c,pressure_kpa$")
  message(FATAL_ERROR "static.csv columns: ${columns}")
endif()
run(0 "1024 samples" bids static.csv --out bids --subject 01)
file(READ ${WORK}/bids/sub-01/motion/sub-01_task-walk_tracksys-imu_channels.tsv channels)
file(READ ${WORK}/bids/sub-01/motion/sub-01_task-walk_tracksys-imu_motion.json sidecar)
file(STRINGS ${WORK}/bids/sub-01/motion/sub-01_task-walk_tracksys-imu_motion.tsv first LIMIT_COUNT 1)
string(REPLACE "\t" ";" cells "${first}")
list(LENGTH cells count)
string(JSON ornt GET "${sidecar}" ORNTChannelCount)
if(NOT channels MATCHES "Sensor_ORNT_quat_w\tquat_w\tORNT\t" OR NOT ornt EQUAL 4 OR NOT count EQUAL 14
   OR NOT first MATCHES "\t0\\.979286375$")
  message(FATAL_ERROR "BIDS orientation: ${ornt} ORNT channels, ${count} cells (${first}):\n${channels}")
endif()
run(0 "'Left Foot': 3 samples, foot_left -> foot.csv"
    import ${EXPORTS}/APDM/apdm_format7.csv --sensor "Left Foot" -o foot.csv)
run(2 "no sensor 'Left Hand'" import ${EXPORTS}/APDM/apdm_format7.csv --sensor "Left Hand" -o hand.csv)
run(2 "MT2022_ACC_GYRO_ROT_MAT_COMMA_00B42D4B.txt:13: the samples' times are unknown"
    import ${EXPORTS}/Xsens/MT2022_ACC_GYRO_ROT_MAT_COMMA_00B42D4B.txt -o xsens.csv)
run(0 "5 samples" import ${EXPORTS}/Xsens/MT2022_ACC_GYRO_ROT_MAT_COMMA_00B42D4B.txt --rate 100
    --placement waist -o xsens.csv)
