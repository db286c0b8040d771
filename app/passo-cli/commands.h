#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis_run.h"
#include "estimation/foot_analysis.h"

namespace passo::cli {

// Exit codes of interfaces.md: 0 ok, 2 bad input or usage, 1 internal failure.
inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;

// Prints "passo-cli: <message>" as one line on stderr and returns kExitBadInput.
int badInput(const std::string& message);

struct AnalyzeOptions {
  std::string walk;
  std::string calibration;
  std::string placement;
  ModelOptions model;                   // shank, thigh, waist: body measures and the personal constant
  std::string modelFile;                // a passo-gait-model file from fit-model
  std::string thighFile;                // shank: the thigh sensor of the same leg (double-segment model)
  std::string otherFootFile;            // foot: the other foot's recording of the walk (left-right symmetry)
  std::string otherFootCalibration;     // the other foot's sensor's calibration file
  std::string workspace;                // with --patient: the record's measures and the stored personal model
  bool treadmill = false;               // foot: belt speed and incline over the steady strides (--from/--to)
  std::string stanceDetector = "shoe";  // foot: shoe (Skog 2010) or gyro (the seed's TH_FS / TH_HO)
  double from_s = -1, to_s = -1;
  std::string jsonOut;
  std::string csvOut;
  std::string pdfOut;
  std::string summaryCsvOut;
  // For the report's header.
  std::string patient;
  int age = 0;  // 0: not given
  std::string sex;
  std::string protocol;
  std::string clinician;
  std::string interpretation;   // printed in the report's interpretation box
  std::string language = "en";  // the report's: en, it, de (the JSON and CSV keep the interface's keys)
};

int analyze(const AnalyzeOptions& options);

#ifdef PASSO_HAVE_REPORT
// The PDF report of an analysis (report_command.cpp: QtGui, offscreen).
Result<void> writeReport(const AnalyzeOptions& options, const AnalysisRun& run, const AppliedCalibration& calibration);
#endif

struct RecordOptions {
  std::vector<std::string> ports;  // one or more devices recorded at once
  std::string protocol;
  int baud = 115200;
  double duration = 0;
  std::vector<std::string> outputs;  // one file per port
  std::string workspace;
  std::string patient;
};

int record(const RecordOptions& options);

struct BidsOptions {
  std::string walk;
  std::string out;
  std::string subject;
  std::string session;
  std::string task = "walk";
  std::string calibration;
};

int bids(const BidsOptions& options);

// `patient export` (the patient's pseudonym to `file`) or `patient import` (`file` into the workspace).
struct PatientOptions {
  std::string action;  // "export" or "import"
  std::string workspace;
  std::string patient;
  std::string file;
};

int patient(const PatientOptions& options);

// `audit`: the workspace's audit log as CSV.
struct AuditOptions {
  std::string workspace;
  std::string out;
};

int audit(const AuditOptions& options);

struct ImportOptions {
  std::string file;       // an APDM Mobility Lab CSV or Xsens MT Manager text export
  std::string sensor;     // its label; may be empty when the export holds one sensor
  double rateHz = 0;      // 0: from the export
  std::string placement;  // empty: guessed from the sensor's label
  std::string out;
  // Another CSV layout, mapped (io/mapped_csv.h): its columns, x y z each, and their units.
  std::vector<std::string> acc, gyr, mag;
  std::string accUnit, gyrUnit, magUnit;
  std::string time;            // the time column; empty: the rows are at --rate
  std::string timeUnit = "s";  // s, ms, us
};

int importExport(const ImportOptions& options);

struct BatchOptions {
  std::string dir;
  std::string out;
  std::string calibration;
  std::string shard;  // "i/N", 1-based; empty: the whole cohort
  int jobs = 1;
  bool force = false;  // analyse again what was analysed before
};

// Exit 0 when every recording was analysed (now or before), 2 when any failed (all are still tried).
int batch(const BatchOptions& options);

// passo-cli fit-model WALK.csv --placement P --distance M [--leg-length ...] -o model.json: the person's
// constant K of the placement's stride-length model from a walk of known distance (first to last heel
// strike), written as a "passo-gait-model" file that `analyze --model` applies.
struct FitModelOptions {
  std::vector<std::string> walks;  // one; three or more at different paces for the speed regression
  bool speedRegression = false;    // fit L = a V + b over the walks instead of the model's constant
  std::string calibration;
  std::string placement;
  ModelOptions model;
  std::string thighFile;            // shank: fit the double-segment model with the same leg's thigh
  std::vector<double> distances_m;  // one for every walk, or one per walk
  std::string out;
  std::string workspace;  // with patient: also store the constant with the patient
  std::string patient;
};
int fitModel(const FitModelOptions& options);
// Sets the personal constant (and model) of a fit-model file; refuses a file for another placement.
Result<void> applyModelFile(const std::string& file, const std::string& placement, ModelOptions& model);
// `flipSession` (gyro): the gain from the turns between that session's poses, the bias from `session`.
int calibrate(const std::string& sensor, const std::string& session, const std::string& output, double fieldUt,
              const std::string& flipSession = {});
int simulate(const std::string& scenario, const std::string& prefix, std::uint64_t seed, double rateHz, bool si);
std::string scenarioHelp();

}  // namespace passo::cli
