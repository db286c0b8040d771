find_package(GTest REQUIRED)
include(GoogleTest)

set(PASSO_TEST_DEFINITIONS
  PASSO_SHARED_DATA_DIR="${PASSO_SHARED_DATA_DIR}"
  PASSO_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources"
  PASSO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  PASSO_VERSION="${PROJECT_VERSION}"
  PASSO_ALGORITHM_VERSION="${PASSO_ALGORITHM_VERSION}")

# Core and io tests: GoogleTest, no Qt anywhere in the binary.
add_executable(core_tests
  core/test_calibration_json.cpp
  core/test_bilateral_timing.cpp
  core/test_calibration_simulated.cpp
  core/test_decimation.cpp
  core/test_device_clock.cpp
  core/test_error.cpp
  core/test_foot_analysis.cpp
  core/test_gait_symmetry.cpp
  core/test_foot_trajectory.cpp
  core/test_gyro_axes_check.cpp
  core/test_imucal_reference.cpp
  core/test_leg_segments.cpp
  core/test_live_segment_strides.cpp
  core/test_navigation_filter.cpp
  core/test_orientation_filter.cpp
  core/test_protocol_decoders.cpp
  core/test_protocol_outcome.cpp
  core/test_real_two_feet.cpp
  core/test_recording_csv.cpp
  core/test_review_values.cpp
  core/test_stride_models.cpp
  core/test_treadmill.cpp
  core/test_units.cpp
  core/test_mapped_csv.cpp
  core/test_vendor_export.cpp
  core/test_waist_analysis.cpp
  core/test_walk_simulator.cpp
  core/test_workspace.cpp
  core/test_signal_filters.cpp
  core/test_zero_velocity.cpp
  core/test_data.h
  core/simulated_unit.h
)
target_include_directories(core_tests PRIVATE core)
target_compile_definitions(core_tests PRIVATE ${PASSO_TEST_DEFINITIONS})
target_link_libraries(core_tests PRIVATE passo_io passo_core GTest::gtest GTest::gtest_main passo_options)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
passo_assert_no_qt(core_tests)

# The layering rule, checked on the built binaries too: nothing Qt in the core's test program; the CLI
# may record through passo_device (QtCore, QtSerialPort) and print reports with QtGui, never Widgets.
add_test(NAME layering.core_links_no_qt
         COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:core_tests> -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/expect_no_qt.cmake)
add_test(NAME layering.cli_links_no_qt_widgets
         COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:passo-cli> "-DPATTERN=libQt6(Widgets|OpenGL)"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/expect_no_qt.cmake)

# passo-cli's exit-code convention (interfaces.md): 0 ok, 2 usage or bad input.
function(passo_cli_test name expected_exit expected_output)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:passo-cli> "-DARGS=${ARGN}"
                   -DEXPECTED_EXIT=${expected_exit} "-DEXPECTED_OUTPUT=${expected_output}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/expect_exit.cmake)
endfunction()
passo_cli_test(version 0 "passo-cli ${PROJECT_VERSION} \\(algorithm ${PASSO_ALGORITHM_VERSION}\\)" --version)
passo_cli_test(help 0 "analyze" --help)
passo_cli_test(no_subcommand 2 "passo-cli: .*subcommand" "")
passo_cli_test(unknown_option 2 "passo-cli: .*--frobnicate" analyze walk.csv --frobnicate)
passo_cli_test(bad_sensor 2 "passo-cli: .*sensor" calibrate compass s.csv -o c.json)
add_test(NAME cli.simulate_and_calibrate
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:passo-cli> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_calibration
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/cli_calibration.cmake)
find_program(PASSO_SQLITE3 sqlite3 REQUIRED)
add_test(NAME cli.analyze
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:passo-cli> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_analyze
                 -DSQLITE3=${PASSO_SQLITE3} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/cli_analyze.cmake)
add_test(NAME cli.batch
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:passo-cli> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_batch
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/cli_batch.cmake)
if(TARGET passo_report)
  find_program(PASSO_PDFTOPPM pdftoppm REQUIRED)
  find_program(PASSO_PDFTOTEXT pdftotext REQUIRED)
  find_program(PASSO_PDFFONTS pdffonts REQUIRED)
  add_test(NAME cli.report_pdf
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:passo-cli> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_report
                   -DPDFTOPPM=${PASSO_PDFTOPPM} -DPDFTOTEXT=${PASSO_PDFTOTEXT} -DPDFFONTS=${PASSO_PDFFONTS}
                   -DSQLITE3=${PASSO_SQLITE3} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/cli_report.cmake)
endif()
add_test(NAME cli.placements
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:passo-cli> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_placements
                 -DSQLITE3=${PASSO_SQLITE3} -DPDFTOTEXT=${PASSO_PDFTOTEXT}
                 -DTRIAL=${PASSO_SHARED_DATA_DIR}/mobgap-lowerback/data_csv/HA/001/TimeMeasure1_Test5_Trial1.csv
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/cli_placements.cmake)
add_test(NAME cli.import
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:passo-cli> -DEXPORTS=${PASSO_SHARED_DATA_DIR}/vendor-exports
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_import -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/cli_import.cmake)
add_test(NAME cli.bad_input_corpus
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:passo-cli> -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/data/bad
                 -DWALK=${PROJECT_SOURCE_DIR}/resources/demo/xio_short_walk.csv
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_bad_input -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/cli_bad_input.cmake)

if(PASSO_BUILD_GUI)
  # Recording through real pseudo-terminals (passo-imu-sim opens them), one test per protocol.
  add_executable(check_recording device/check_recording.cpp)
  target_link_libraries(check_recording PRIVATE passo_io passo_options)
  foreach(protocol imuline xbus ximu3)
    add_test(NAME device.pty_recording_${protocol}
             COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:passo-imu-sim> -DCLI=$<TARGET_FILE:passo-cli>
                     -DCHECK=$<TARGET_FILE:check_recording> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pty_${protocol}
                     -DPROTOCOL=${protocol} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/pty_recording.cmake)
    set_tests_properties(device.pty_recording_${protocol} PROPERTIES TIMEOUT 60 RUN_SERIAL TRUE)
  endforeach()
  add_executable(check_alignment device/check_alignment.cpp)
  target_link_libraries(check_alignment PRIVATE passo_io passo_options)
  add_test(NAME device.two_devices_on_one_time_base
           COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:passo-imu-sim> -DCLI=$<TARGET_FILE:passo-cli>
                   -DCHECK=$<TARGET_FILE:check_alignment> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pty_two_devices
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/pty_two_devices.cmake)
  set_tests_properties(device.two_devices_on_one_time_base PROPERTIES TIMEOUT 60 RUN_SERIAL TRUE)
  add_test(NAME device.kill9_keeps_the_recording
           COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:passo-imu-sim> -DCLI=$<TARGET_FILE:passo-cli>
                   -DCHECK=$<TARGET_FILE:check_recording> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pty_kill9
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/pty_kill9.cmake)
  set_tests_properties(device.kill9_keeps_the_recording PROPERTIES TIMEOUT 60 RUN_SERIAL TRUE)
  add_test(NAME device.unplug_and_plug_back
           COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:passo-imu-sim> -DCLI=$<TARGET_FILE:passo-cli>
                   -DCHECK=$<TARGET_FILE:check_recording> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pty_unplug
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/pty_unplug.cmake)
  set_tests_properties(device.unplug_and_plug_back PROPERTIES TIMEOUT 60 RUN_SERIAL TRUE)

  add_test(NAME ui.translations_complete
           COMMAND ${CMAKE_COMMAND}
                   "-DTS_FILES=${PROJECT_SOURCE_DIR}/translations/passo_it.ts;${PROJECT_SOURCE_DIR}/translations/passo_de.ts"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/translations_complete.cmake)

  # Widget tests without a display.
  add_executable(ui_tests ui/test_main_window.cpp)
  set_target_properties(ui_tests PROPERTIES AUTOMOC ON)
  target_compile_definitions(ui_tests PRIVATE ${PASSO_TEST_DEFINITIONS}
                             PASSO_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
  target_link_libraries(ui_tests PRIVATE passo_ui Qt6::Test passo_options)
  add_test(NAME ui.widgets COMMAND ui_tests)
  set_tests_properties(ui.widgets PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

  add_executable(review_tests ui/test_review.cpp)
  set_target_properties(review_tests PROPERTIES AUTOMOC ON)
  target_compile_definitions(review_tests PRIVATE ${PASSO_TEST_DEFINITIONS}
                             PASSO_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
  target_include_directories(review_tests PRIVATE core)  # test_data.h: the shared recordings
  target_link_libraries(review_tests PRIVATE passo_ui Qt6::Test passo_options)
  add_test(NAME ui.review COMMAND review_tests)
  set_tests_properties(ui.review PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

  add_executable(recording_tests ui/test_recording.cpp)
  set_target_properties(recording_tests PROPERTIES AUTOMOC ON)
  target_compile_definitions(recording_tests PRIVATE PASSO_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
  target_link_libraries(recording_tests PRIVATE passo_ui Qt6::Test passo_options)
  target_include_directories(recording_tests PRIVATE core)  # simulated_unit.h: a simulated unit's sessions
  add_test(NAME ui.recording COMMAND recording_tests)
  set_tests_properties(ui.recording PROPERTIES RUN_SERIAL TRUE TIMEOUT 120
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen;PASSO_IMU_SIM=$<TARGET_FILE:passo-imu-sim>")

  # The same program under a real X server: the whole clinical path in a shown main window (3D view).
  add_test(NAME ui.whole_path COMMAND recording_tests wholePathFromPatientToReview)
  set_tests_properties(ui.whole_path PROPERTIES RUN_SERIAL TRUE TIMEOUT 120
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb;PASSO_IMU_SIM=$<TARGET_FILE:passo-imu-sim>")

  # OpenGL tests: need an X server (xvfb-run); they skip with exit code 77 when there is none.
  add_executable(gl_tests ui/test_review_gl.cpp)
  set_target_properties(gl_tests PROPERTIES AUTOMOC ON)
  target_compile_definitions(gl_tests PRIVATE ${PASSO_TEST_DEFINITIONS}
                             PASSO_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
  target_link_libraries(gl_tests PRIVATE passo_ui Qt6::Test passo_options)
  add_test(NAME ui.review_gl COMMAND gl_tests)
  set_tests_properties(ui.review_gl PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb" SKIP_RETURN_CODE 77)
endif()
