# passo_io: formats, protocol decoders, workspace storage. No Qt.
find_package(nlohmann_json 3.10 REQUIRED)
find_package(SQLite3 REQUIRED)

add_library(passo_io STATIC
  analysis_json.cpp
  bids_motion.cpp
  calibration_json.cpp
  device_clock.cpp
  imuline_decoder.cpp
  json_util.cpp
  protocol_decoder.cpp
  protocol_encoder.cpp
  recording_csv.cpp
  recording_pair.cpp
  recording_writer.cpp
  segment_analysis_json.cpp
  simulated_device.cpp
  sqlite_db.cpp
  simulation_truth_json.cpp
  stride_csv.cpp
  summary_csv.cpp
  text_fields.cpp
  xbus_decoder.cpp
  workspace.cpp
  ximu3_decoder.cpp
  text_file.cpp
  mapped_csv.cpp
  vendor_export.cpp
  visit_history.cpp
  walk_outcome_json.cpp
)
target_include_directories(passo_io SYSTEM PRIVATE "${PASSO_FAST_FLOAT_INCLUDE}")
target_link_libraries(passo_io PUBLIC passo_core nlohmann_json::nlohmann_json SQLite::SQLite3 passo_options)
