// passo-cli: the headless command line of interfaces.md ("Command line: passo-cli").
// Exit 0 on success, 2 on bad input or usage (one line on stderr), 1 on internal failure.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <iostream>
#include <string>
#include <thread>

#include "commands.h"
#include "estimation/version.h"

using namespace passo::cli;

namespace {

// What the shank, thigh and lower-back stride-length models need: the patient record's measures and the
// person's constant.
void addModelOptions(CLI::App& command, ModelOptions& m) {
  command
      .add_option_function<double>(
          "--leg-length", [&m](double v) { m.body.legLength_m = v; },
          "Shank/thigh/waist: leg length, greater trochanter to floor, m")
      ->check(CLI::Range(0.3, 1.5));
  command
      .add_option_function<double>(
          "--height", [&m](double v) { m.body.height_m = v; },
          "Shank/thigh/waist: body height, m (segment lengths from Winter's proportions)")
      ->check(CLI::Range(0.5, 2.5));
  command
      .add_option_function<double>(
          "--sensor-height", [&m](double v) { m.body.sensorHeight_m = v; },
          "Waist: the sensor's height above the floor standing, m")
      ->check(CLI::Range(0.3, 1.6));
  command
      .add_option_function<double>(
          "--model-k", [&m](double v) { m.k = v; }, "The person's model constant K")
      ->check(CLI::Range(0.2, 5.0));
  command.add_option("--length-model", m.lengthModel, "Waist: pendulum (Zijlstra and Hof) or peak-to-peak (Fang)")
      ->check(CLI::IsMember({"pendulum", "peak-to-peak"}));
}

}  // namespace

#ifndef PASSO_HAVE_DEVICE
namespace {

int notImplemented(const std::string& what) {
  return badInput(what + ": not implemented yet");
}

}  // namespace
#endif

int main(int argc, char** argv) {
  CLI::App app{"Passo: clinical gait assessment with body-worn IMUs (headless)", "passo-cli"};
  app.set_version_flag("--version", std::string("passo-cli ") + std::string(passo::programVersion()) + " (algorithm " +
                                        std::string(passo::algorithmVersion()) + ")");
  app.require_subcommand(1);

  CLI::App* calibrate = app.add_subcommand("calibrate", "Calibrate a sensor from a calibration session");
  std::string sensor;
  std::string session;
  std::string calibrationOut;
  calibrate->add_option("sensor", sensor, "accel, gyro or mag")
      ->required()
      ->check(CLI::IsMember({"accel", "gyro", "mag"}));
  calibrate->add_option("session", session, "Calibration session recording (.csv)")->required();
  calibrate->add_option("-o,--output", calibrationOut, "Calibration file (.json); a block is added if it exists")
      ->required();
  double fieldUt = 50;
  calibrate->add_option("--field-ut", fieldUt, "Local geomagnetic field strength, uT (mag; 50 when unknown)")
      ->check(CLI::PositiveNumber);
  std::string flipSession;
  calibrate->add_option("--flips", flipSession,
                        "Gyro from a rest session: the gain from the turns between the poses of this session (the "
                        "accelerometer's faces and edges, or free-hand poses; Tedaldi et al. 2014)");

  CLI::App* analyze = app.add_subcommand("analyze", "Gait phases, strides and the 3D path of a walk");
  AnalyzeOptions analyzeOptions;
  analyze->add_option("walk", analyzeOptions.walk, "Recording (.csv)")->required();
  analyze->add_option("--calibration", analyzeOptions.calibration, "Calibration file (.json)");
  analyze->add_option("--placement", analyzeOptions.placement,
                      "foot_left, foot_right, shank_*, thigh_*, waist (default: the recording's, else foot_right)");
  addModelOptions(*analyze, analyzeOptions.model);
  analyze->add_option("--thigh", analyzeOptions.thighFile,
                      "Shank: the same leg's thigh recording, one time base (double-segment model)");
  analyze->add_option(
      "--other-foot", analyzeOptions.otherFootFile,
      "Foot: the other foot's recording of the same walk (through --other-calibration, else the workspace's "
      "calibration of its unit, else its nominal gains): its summary and the left-right symmetry in the JSON "
      "and the report");
  analyze->add_option("--other-calibration", analyzeOptions.otherFootCalibration,
                      "The other foot's sensor's calibration file (.json)");
  analyze->add_option("--model", analyzeOptions.modelFile, "Personal stride-length model (.json from fit-model)");
  analyze->add_option("--workspace", analyzeOptions.workspace,
                      "The unit's latest calibration (without --calibration); with --patient: the record's height "
                      "and leg length, the patient's stored model");
  analyze->add_flag("--treadmill", analyzeOptions.treadmill, "Foot on a treadmill: belt speed and incline");
  analyze
      ->add_option("--stance-detector", analyzeOptions.stanceDetector,
                   "Foot: shoe (Skog et al. 2010, the default) or gyro (the seed's gait-phase detector)")
      ->check(CLI::IsMember({"shoe", "gyro"}));
  analyze->add_option("--from", analyzeOptions.from_s, "--treadmill: strides from this time on, s (steady state)");
  analyze->add_option("--to", analyzeOptions.to_s, "--treadmill: strides up to this time, s");
  analyze->add_option("--json", analyzeOptions.jsonOut, "Analysis result (.json)");
  analyze->add_option("--csv", analyzeOptions.csvOut, "Stride table (.csv)");
  analyze->add_option("--pdf", analyzeOptions.pdfOut, "Report (.pdf)");
  analyze->add_option("--summary-csv", analyzeOptions.summaryCsvOut, "Gait summary, one row (.csv)");
  analyze->add_option("--patient", analyzeOptions.patient, "Report: the patient's pseudonymous id");
  analyze->add_option("--age", analyzeOptions.age, "Report: age in years (for the normative bands)")
      ->check(CLI::Range(1, 120));
  analyze->add_option("--sex", analyzeOptions.sex, "Report: female or male (for the normative bands)")
      ->check(CLI::IsMember({"female", "male"}));
  analyze->add_option("--protocol", analyzeOptions.protocol,
                      "The test protocol, e.g. '10 m walk': its own result in the JSON and the report");
  analyze->add_option("--clinician", analyzeOptions.clinician, "Report: who ran the test");
  analyze->add_option("--interpretation", analyzeOptions.interpretation,
                      "Report: the clinician's interpretation, printed in its box (empty: to write by hand)");
  analyze->add_option("--language", analyzeOptions.language, "Report: its language, en (the default), it or de")
      ->check(CLI::IsMember({"en", "it", "de"}));

  CLI::App* fit = app.add_subcommand("fit-model", "A person's stride-length constant from a walk of known distance");
  passo::cli::FitModelOptions fitOptions;
  fit->add_option("walk", fitOptions.walks,
                  "Recording of the calibration walk (.csv); with --speed-regression, three or more at different paces")
      ->required();
  fit->add_flag("--speed-regression", fitOptions.speedRegression,
                "Fit the person's stride length against speed, L = a V + b, over walks at different paces (the seed's "
                "walking-speed calibration) instead of the model's constant");
  fit->add_option("--calibration", fitOptions.calibration, "Calibration file (.json)");
  fit->add_option("--placement", fitOptions.placement, "shank_*, thigh_*, waist (default: the recording's)");
  fit->add_option("--distance", fitOptions.distances_m,
                  "Distance walked from the first to the last heel strike, m (one for all walks, or one per walk)")
      ->required()
      ->check(CLI::PositiveNumber);
  addModelOptions(*fit, fitOptions.model);
  fit->add_option("--thigh", fitOptions.thighFile, "Shank: the same leg's thigh recording (double-segment model)");
  fit->add_option("-o,--output", fitOptions.out, "Model file (.json)");
  fit->add_option("--workspace", fitOptions.workspace,
                  "Also store the constant or the regression with the patient (SQLite workspace)");
  fit->add_option("--patient", fitOptions.patient, "The patient's pseudonymous id in the workspace");

  CLI::App* record = app.add_subcommand("record", "Record from a sensor on a serial port");
  RecordOptions recordOptions;
  record->add_option("--port", recordOptions.ports, "Serial port, e.g. /dev/ttyUSB0; repeat for more devices")
      ->required();
  record->add_option("--protocol", recordOptions.protocol, "imuline, xbus or ximu3")
      ->required()
      ->check(CLI::IsMember({"imuline", "xbus", "ximu3"}));
  record->add_option("--baud", recordOptions.baud, "Baud rate");
  record->add_option("--duration", recordOptions.duration, "Seconds to record")->required()->check(CLI::PositiveNumber);
  record->add_option("-o,--output", recordOptions.outputs, "Recording (.csv), one per --port")->required();
  record->add_option("--workspace", recordOptions.workspace,
                     "Also store the samples, as they arrive, in this workspace (SQLite)");
  record->add_option("--patient", recordOptions.patient, "The patient's pseudonymous id in the workspace");

  CLI::App* simulate = app.add_subcommand("simulate", "Synthetic sessions with ground truth");
  std::string scenario;
  std::string prefix;
  std::uint64_t seed = 1;
  double simRate = 200;
  simulate->add_option("scenario", scenario, "Scenario name")->required();
  simulate->add_option("-o,--output", prefix, "Output prefix (PREFIX.csv, PREFIX.truth.json)")->required();
  simulate->add_option("--seed", seed, "Random seed (the sensor unit and the noise)");
  simulate->add_option("--rate", simRate, "Sample rate, Hz")->check(CLI::Range(10.0, 2000.0));
  bool simSi = false;
  simulate->add_flag("--si", simSi, "Write SI units (through the unit's true calibration) instead of raw counts");
  simulate->footer(scenarioHelp());

  CLI::App* batch = app.add_subcommand("batch", "Analyse every recording in a folder, in parallel");
  BatchOptions batchOptions;
  batchOptions.jobs = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  batch->add_option("dir", batchOptions.dir, "Folder of recordings (*.csv, subfolders included)")->required();
  batch->add_option("--jobs", batchOptions.jobs, "Parallel jobs (default: one per core)")->check(CLI::PositiveNumber);
  batch->add_option("--out", batchOptions.out, "Output folder (mirrors DIR; cohort_summary.csv)")->required();
  batch->add_option("--calibration", batchOptions.calibration,
                    "Calibration for recordings without their own NAME.calibration.json");
  batch->add_option("--shard", batchOptions.shard, "Only the i-th of N shares of the cohort (i/N, 1 <= i <= N)");
  batch->add_flag("--force", batchOptions.force, "Analyse again what was analysed before");

  CLI::App* bids = app.add_subcommand("bids", "Export a recording as a BIDS motion dataset");
  BidsOptions bidsOptions;
  bids->add_option("walk", bidsOptions.walk, "Recording (.csv)")->required();
  bids->add_option("--out", bidsOptions.out, "BIDS dataset folder")->required();
  bids->add_option("--subject", bidsOptions.subject, "Subject label (letters and digits)")->required();
  bids->add_option("--session", bidsOptions.session, "Session label");
  bids->add_option("--task", bidsOptions.task, "Task label (default: walk)");
  bids->add_option("--calibration", bidsOptions.calibration, "Calibration file (.json)");

  CLI::App* import = app.add_subcommand(
      "import", "One sensor of an APDM or Xsens export, or a CSV of another layout, as a Passo recording");
  ImportOptions importOptions;
  import->add_option("export", importOptions.file, "APDM Mobility Lab CSV or Xsens MT Manager text export")->required();
  import->add_option("--sensor", importOptions.sensor, "The sensor's label in the export (e.g. 'Left Foot')");
  import->add_option("--rate", importOptions.rateHz, "Sample rate, Hz, for an export that does not say it")
      ->check(CLI::Range(1.0, 10000.0));
  import->add_option("--placement", importOptions.placement,
                     "foot_left, shank_right, waist, ... (default: from the label)");
  import->add_option("-o,--output", importOptions.out, "Passo recording (.csv)")->required();
  // Another CSV layout, read through an explicit mapping of its columns and units.
  import->add_option("--acc", importOptions.acc, "Another layout: its accelerometer's x,y,z columns")
      ->expected(3)
      ->delimiter(',');
  import->add_option("--gyr", importOptions.gyr, "... its gyroscope's x,y,z columns")->expected(3)->delimiter(',');
  import->add_option("--mag", importOptions.mag, "... its magnetometer's x,y,z columns")->expected(3)->delimiter(',');
  import->add_option("--acc-unit", importOptions.accUnit, "... their units: m/s^2 or g");
  import->add_option("--gyr-unit", importOptions.gyrUnit, "... rad/s or deg/s");
  import->add_option("--mag-unit", importOptions.magUnit, "... uT, gauss or mG");
  import->add_option("--time", importOptions.time, "... its time column (without one, the rows are at --rate)");
  import->add_option("--time-unit", importOptions.timeUnit, "... the time column's unit")
      ->check(CLI::IsMember({"s", "ms", "us"}));

  CLI::App* patient = app.add_subcommand("patient", "Move a patient between workspaces: export, import");
  patient->require_subcommand(1);
  PatientOptions patientOptions;
  CLI::App* patientExport = patient->add_subcommand("export",
                                                    "A patient with their sessions, recordings, analyses "
                                                    "and models, as one JSON file");
  patientExport->add_option("--workspace", patientOptions.workspace, "Workspace (SQLite)")->required();
  patientExport->add_option("--patient", patientOptions.patient, "The patient's pseudonymous id")->required();
  patientExport->add_option("-o,--output", patientOptions.file, "Patient export (.json)")->required();
  CLI::App* patientImport = patient->add_subcommand("import", "A patient export into this workspace (a new patient)");
  patientImport->add_option("--workspace", patientOptions.workspace, "Workspace (SQLite)")->required();
  patientImport->add_option("export", patientOptions.file, "Patient export (.json)")->required();

  CLI::App* audit = app.add_subcommand("audit", "The workspace's audit log (what changed, when, by whom) as CSV");
  AuditOptions auditOptions;
  audit->add_option("--workspace", auditOptions.workspace, "Workspace (SQLite)")->required();
  audit->add_option("-o,--output", auditOptions.out, "Audit log (.csv)")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "passo-cli: " << e.what() << '\n';
    return kExitBadInput;
  }

  try {
    if (calibrate->parsed()) return passo::cli::calibrate(sensor, session, calibrationOut, fieldUt, flipSession);
    if (analyze->parsed()) return passo::cli::analyze(analyzeOptions);
    if (record->parsed()) {
#ifdef PASSO_HAVE_DEVICE
      return passo::cli::record(recordOptions);
#else
      return notImplemented("record (built without Qt SerialPort)");
#endif
    }
    if (simulate->parsed()) return passo::cli::simulate(scenario, prefix, seed, simRate, simSi);
    if (batch->parsed()) return passo::cli::batch(batchOptions);
    if (fit->parsed()) return passo::cli::fitModel(fitOptions);
    if (bids->parsed()) return passo::cli::bids(bidsOptions);
    if (import->parsed()) return passo::cli::importExport(importOptions);
    if (audit->parsed()) return passo::cli::audit(auditOptions);
    if (patient->parsed()) {
      patientOptions.action = patientExport->parsed() ? "export" : "import";
      return passo::cli::patient(patientOptions);
    }
  } catch (const std::exception& e) {
    std::cerr << "passo-cli: internal error: " << e.what() << '\n';
    return kExitInternal;
  }
  return kExitOk;
}
