#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "estimation/calibration.h"
#include "estimation/error.h"
#include "estimation/stride_models.h"
#include "io/device_sample.h"
#include "io/sqlite_db.h"

namespace passo {

struct Patient {
  std::int64_t id = 0;
  std::string pseudonym;  // the id the clinic uses; names are optional
  std::string name;
  std::optional<int> birthYear;
  std::string sex;  // "female", "male", "other", "" (not recorded)
  std::optional<double> height_m;
  std::optional<double> legLength_m;
  std::optional<double> footLength_m;
  std::string notes;
};

struct SessionRecord {
  std::int64_t id = 0;
  std::int64_t patientId = 0;
  std::string date;      // ISO-8601
  std::string protocol;  // "10 m walk", "2-minute walk", "6-minute walk", "Timed Up and Go", "free walk", "treadmill"
  std::string placement;
  std::string device;
  std::optional<std::int64_t> calibrationId;
};

struct StoredAnalysis {
  std::int64_t id = 0;
  std::int64_t sessionId = 0;
  std::string algorithmVersion;
  std::string created;
  std::string resultJson;
};

// The clinician's interpretation of a session's walk, as its report prints it (the Report step's).
struct Interpretation {
  std::int64_t sessionId = 0;
  std::string clinician;
  std::string text;
  std::string written;  // ISO-8601; empty when storing: now
};

// A person's constant of a stride-length model (stride_models.h), fitted on a walk of known distance.
struct GaitModel {
  std::int64_t id = 0;
  std::int64_t patientId = 0;
  std::string placement;    // waist, shank_left, ...
  std::string lengthModel;  // "pendulum", "peak-to-peak", "double-segment", "speed-regression"
  double k = 1;             // the model's constant (unused by the speed regression)
  double distance_m = 0;    // of the calibration walk (the walks' total for the speed regression)
  std::string source;       // the calibration walk's file or recording (the walks', comma-separated)
  std::string fitted;       // ISO-8601; empty when storing: now
  std::optional<SpeedRegression> speedRegression;  // the person's L = a V + b (the seed's speed calibration)
  // The analysis that fitted it (version.h): empty when storing means this one. Read back empty, or
  // kAlgorithmNotRecorded from an export without it: stored before the workspace kept it (0.3.0 or older).
  std::string algorithmVersion;
};

inline constexpr const char* kAlgorithmNotRecorded = "not recorded";

// Whether the analysis running now fitted `model`: a constant fitted on another algorithm's excursions or
// angles may no longer be the person's (0.4.0 changed the lower back's step excursion). The versions' major
// and minor numbers decide; a patch changes nothing a model is fitted on.
bool fittedByThisAlgorithm(const GaitModel& model);
// The algorithm version that fitted `model`; none when it was not recorded.
std::optional<std::string> fittingAlgorithm(const GaitModel& model);

struct AuditEntry {
  std::string at;
  std::string user;
  std::string action;
  std::string details;
};

// The clinic's workspace: a real SQLite database (WAL journal, `PRAGMA user_version` migrations) with
// patients, sessions, recordings (raw samples in chunks, written as they arrive), analysis results tagged
// with the algorithm version, calibrations per sensor unit and an append-only audit log. A recording not
// finished (a crash) is found at the next start and recovered, never lost.
class Workspace {
 public:
  static constexpr int kSchemaVersion = 5;

  static Result<Workspace> open(const std::string& path);
  [[nodiscard]] int schemaVersion() const { return m_version; }
  [[nodiscard]] const std::string& path() const { return m_db.file(); }

  Result<std::int64_t> addPatient(const Patient& patient);
  Result<void> updatePatient(const Patient& patient);                               // by id; audited
  Result<std::vector<Patient>> findPatients(const std::string& text = {});          // pseudonym or name contains text
  Result<std::optional<Patient>> patientByPseudonym(const std::string& pseudonym);  // exactly that one
  Result<std::int64_t> addSession(const SessionRecord& session);
  Result<std::vector<SessionRecord>> sessionsOf(std::int64_t patientId);

  // Every interpretation written is kept (audited), the latest being the session's: a report reissued with a
  // changed interpretation leaves the earlier one on record.
  Result<void> storeInterpretation(const Interpretation& interpretation);
  Result<std::vector<Interpretation>> interpretationsOf(std::int64_t sessionId);  // oldest first
  Result<std::int64_t> beginRecording(std::int64_t sessionId, const std::string& placement, const std::string& device);
  Result<void> appendSamples(std::int64_t recordingId, const std::vector<DeviceSample>& samples);
  Result<void> finishRecording(std::int64_t recordingId);
  Result<std::vector<std::int64_t>> unfinishedRecordings();
  Result<void> recoverRecording(std::int64_t recordingId);  // keeps every stored sample, marks it recovered
  Result<std::vector<DeviceSample>> recordingSamples(std::int64_t recordingId);

  Result<std::int64_t> storeAnalysis(std::int64_t sessionId, std::optional<std::int64_t> recordingId,
                                     const std::string& resultJson, const std::string& algorithmVersion);
  Result<std::vector<StoredAnalysis>> analysesOf(std::int64_t sessionId);  // oldest first
  Result<std::int64_t> storeCalibration(const std::string& device, const std::string& calibrationJson);
  Result<std::vector<std::string>> calibrationsOf(const std::string& device);  // oldest first
  // The unit's latest calibration, parsed; with `notAfter` (ISO-8601 UTC, a recording's start) the latest
  // stored by then, so a walk keeps the calibration of its day when the unit is calibrated again later.
  // None when the workspace holds none (by then) for it.
  Result<std::optional<Calibration>> latestCalibration(const std::string& device, const std::string& notAfter = {});

  // The person's stride-length model constants, the latest per placement applied to later walks.
  Result<std::int64_t> storeGaitModel(const GaitModel& model);  // audited
  Result<std::optional<GaitModel>> latestGaitModel(std::int64_t patientId, const std::string& placement);

  Result<void> audit(const std::string& action, const std::string& details);
  Result<std::vector<AuditEntry>> auditLog();

  // A patient with everything of theirs, as JSON, and back into another workspace (new ids).
  Result<nlohmann::ordered_json> exportPatient(std::int64_t patientId);
  Result<std::int64_t> importPatient(const nlohmann::ordered_json& exported);

 private:
  explicit Workspace(SqliteDb db) : m_db(std::move(db)) {}
  Result<void> migrate();

  SqliteDb m_db;
  int m_version = 0;
};

}  // namespace passo
