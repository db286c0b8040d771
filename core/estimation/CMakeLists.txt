# passo_core: the estimation core. Eigen only: no Qt, no I/O libraries.
add_library(passo_core STATIC
  accel_calibration.cpp
  analysis_corrections.cpp
  bilateral_timing.cpp
  body_measures.cpp
  calibration.cpp
  calibration_comparison.cpp
  calibration_sessions.cpp
  decimation.cpp
  error.cpp
  foot_analysis.cpp
  foot_frame.cpp
  gyro_axes_check.cpp
  foot_trajectory.cpp
  gait_cycle.cpp
  gait_events.cpp
  gait_symmetry.cpp
  gyro_calibration.cpp
  gyro_flips.cpp
  leg_segment_analysis.cpp
  leg_simulator.cpp
  live_gait.cpp
  live_segment_strides.cpp
  imu_simulator.cpp
  mag_calibration.cpp
  motion_script.cpp
  navigation_filter.cpp
  normative_bands.cpp
  orientation_filter.cpp
  placement_analysis.cpp
  protocol_outcome.cpp
  quintic.cpp
  recording.cpp
  report_values.cpp
  segment_analysis.cpp
  sensor_model.cpp
  signal_filters.cpp
  simulation_scenarios.cpp
  static_segments.cpp
  stride_models.cpp
  stride_parameters.cpp
  treadmill.cpp
  units.cpp
  version.cpp
  waist_analysis.cpp
  walk_simulator.cpp
  zero_velocity.cpp
)
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS
  "PASSO_VERSION=\"${PROJECT_VERSION}\";PASSO_ALGORITHM_VERSION=\"${PASSO_ALGORITHM_VERSION}\"")
target_include_directories(passo_core PUBLIC "${PROJECT_SOURCE_DIR}/core")
target_include_directories(passo_core SYSTEM PUBLIC "${PASSO_TL_EXPECTED_INCLUDE}")
target_link_libraries(passo_core PUBLIC Eigen3::Eigen passo_options)
