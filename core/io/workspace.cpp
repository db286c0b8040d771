#include "io/workspace.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include <unistd.h>

#include "estimation/version.h"
#include "io/calibration_json.h"

namespace passo {

namespace {

// Migration steps: index i takes the schema from version i to i + 1. Never edit a released step; add one.
const char* const kMigrations[] = {
    R"sql(
CREATE TABLE patient(
  id INTEGER PRIMARY KEY, pseudonym TEXT UNIQUE NOT NULL, name TEXT NOT NULL DEFAULT '', birth_year INTEGER,
  sex TEXT NOT NULL DEFAULT '', height_m REAL, leg_length_m REAL, foot_length_m REAL, notes TEXT NOT NULL DEFAULT '',
  created TEXT NOT NULL);
CREATE TABLE calibration(
  id INTEGER PRIMARY KEY, device TEXT NOT NULL, created TEXT NOT NULL, calibration_json TEXT NOT NULL);
CREATE TABLE session(
  id INTEGER PRIMARY KEY, patient_id INTEGER NOT NULL REFERENCES patient(id), date TEXT NOT NULL,
  protocol TEXT NOT NULL, placement TEXT NOT NULL DEFAULT '', device TEXT NOT NULL DEFAULT '',
  calibration_id INTEGER REFERENCES calibration(id));
CREATE TABLE recording(
  id INTEGER PRIMARY KEY, session_id INTEGER NOT NULL REFERENCES session(id), placement TEXT NOT NULL DEFAULT '',
  device TEXT NOT NULL DEFAULT '', started TEXT NOT NULL, finished TEXT, samples INTEGER NOT NULL DEFAULT 0,
  recovered INTEGER NOT NULL DEFAULT 0);
CREATE TABLE recording_chunk(
  recording_id INTEGER NOT NULL REFERENCES recording(id), chunk INTEGER NOT NULL, samples INTEGER NOT NULL,
  data BLOB NOT NULL, PRIMARY KEY(recording_id, chunk));
CREATE TABLE analysis(
  id INTEGER PRIMARY KEY, session_id INTEGER NOT NULL REFERENCES session(id), recording_id INTEGER REFERENCES recording(id),
  algorithm_version TEXT NOT NULL, created TEXT NOT NULL, result_json TEXT NOT NULL);
CREATE TABLE audit(id INTEGER PRIMARY KEY, at TEXT NOT NULL, user TEXT NOT NULL, action TEXT NOT NULL, details TEXT NOT NULL);
CREATE TRIGGER audit_is_append_only_update BEFORE UPDATE ON audit BEGIN SELECT RAISE(ABORT, 'the audit log is append-only'); END;
CREATE TRIGGER audit_is_append_only_delete BEFORE DELETE ON audit BEGIN SELECT RAISE(ABORT, 'the audit log is append-only'); END;
)sql",
    // 1 -> 2: a person's stride-length model constants (passo-cli fit-model), kept with the patient.
    R"sql(
CREATE TABLE gait_model(
  id INTEGER PRIMARY KEY, patient_id INTEGER NOT NULL REFERENCES patient(id), placement TEXT NOT NULL,
  length_model TEXT NOT NULL, k REAL NOT NULL, distance_m REAL NOT NULL, source TEXT NOT NULL DEFAULT '',
  fitted TEXT NOT NULL);
)sql",
    // 2 -> 3: the seed's walking-speed calibration, a person's line L = a V + b (fit-model --speed-regression),
    // kept beside the constants (length_model 'speed-regression'; its k is unused).
    R"sql(
ALTER TABLE gait_model ADD COLUMN slope_m_per_mps REAL;
ALTER TABLE gait_model ADD COLUMN intercept_m REAL;
ALTER TABLE gait_model ADD COLUMN r2 REAL;
)sql",
    // 3 -> 4: which analysis fitted a model ('' for those stored before: algorithm 0.3.0 or older).
    R"sql(
ALTER TABLE gait_model ADD COLUMN algorithm_version TEXT NOT NULL DEFAULT '';
)sql",
    // 4 -> 5: the clinician's interpretation of a session's walk, as the report prints it; every one written
    // is kept (the latest is the session's).
    R"sql(
CREATE TABLE interpretation(
  id INTEGER PRIMARY KEY, session_id INTEGER NOT NULL REFERENCES session(id), clinician TEXT NOT NULL DEFAULT '',
  text TEXT NOT NULL, written TEXT NOT NULL);
)sql",
};

constexpr int kFields = 11;  // device time, acc xyz, gyr xyz, mag xyz (NaN: none), seq (-1: none)

std::vector<std::uint8_t> pack(const std::vector<DeviceSample>& samples) {
  std::vector<double> v;
  v.reserve(samples.size() * kFields);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const DeviceSample& s : samples) {
    v.push_back(s.deviceTime_s);
    for (int i = 0; i < 3; ++i) v.push_back(s.acc[i]);
    for (int i = 0; i < 3; ++i) v.push_back(s.gyr[i]);
    for (int i = 0; i < 3; ++i) v.push_back(s.mag ? (*s.mag)[i] : nan);
    v.push_back(s.seq ? static_cast<double>(*s.seq) : -1.0);
  }
  std::vector<std::uint8_t> bytes(v.size() * sizeof(double));
  std::memcpy(bytes.data(), v.data(), bytes.size());
  return bytes;
}

void unpack(const std::vector<std::uint8_t>& bytes, std::vector<DeviceSample>& out) {
  std::vector<double> v(bytes.size() / sizeof(double));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(double));
  for (std::size_t i = 0; i + kFields <= v.size(); i += kFields) {
    DeviceSample s;
    s.deviceTime_s = v[i];
    s.acc = Eigen::Vector3d(v[i + 1], v[i + 2], v[i + 3]);
    s.gyr = Eigen::Vector3d(v[i + 4], v[i + 5], v[i + 6]);
    if (!std::isnan(v[i + 7])) s.mag = Eigen::Vector3d(v[i + 7], v[i + 8], v[i + 9]);
    if (v[i + 10] >= 0) s.seq = static_cast<std::uint64_t>(v[i + 10]);
    out.push_back(s);
  }
}

std::string machineUser() {
  if (const char* u = std::getenv("USER"); u && *u) return u;
  if (const char* u = getlogin(); u && *u) return u;
  return "uid " + std::to_string(getuid());
}

template <class T>
Result<T> failure(const Error& e) {
  return tl::unexpected(e);
}

}  // namespace

Result<Workspace> Workspace::open(const std::string& path) {
  auto db = SqliteDb::open(path);
  if (!db) return failure<Workspace>(db.error());
  Workspace ws(std::move(*db));
  // WAL: readers never block the recorder's writes, and a crash never corrupts committed chunks.
  if (auto ok = ws.m_db.exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA foreign_keys=ON;"); !ok) {
    return failure<Workspace>(ok.error());
  }
  if (auto ok = ws.migrate(); !ok) return failure<Workspace>(ok.error());
  return ws;
}

Result<void> Workspace::migrate() {
  auto version = m_db.prepare("PRAGMA user_version");
  if (!version) return tl::unexpected(version.error());
  (void)version->step();
  m_version = static_cast<int>(version->integer(0));
  if (m_version > kSchemaVersion) {
    return fail("the workspace was made by a newer Passo (schema " + std::to_string(m_version) + ", this reads " +
                    std::to_string(kSchemaVersion) + ")",
                m_db.file());
  }
  for (int v = m_version; v < kSchemaVersion; ++v) {
    const std::string step =
        std::string("BEGIN;") + kMigrations[v] + "PRAGMA user_version=" + std::to_string(v + 1) + ";COMMIT;";
    if (auto ok = m_db.exec(step); !ok) {
      (void)m_db.exec("ROLLBACK;");
      return ok;
    }
    m_version = v + 1;
  }
  return {};
}

Result<void> Workspace::audit(const std::string& action, const std::string& details) {
  auto st = m_db.prepare("INSERT INTO audit(at, user, action, details) VALUES(?, ?, ?, ?)");
  if (!st) return tl::unexpected(st.error());
  return st->bind(1, isoTimestampNow()).bind(2, machineUser()).bind(3, action).bind(4, details).run();
}

Result<std::vector<AuditEntry>> Workspace::auditLog() {
  auto st = m_db.prepare("SELECT at, user, action, details FROM audit ORDER BY id");
  if (!st) return failure<std::vector<AuditEntry>>(st.error());
  std::vector<AuditEntry> out;
  while (true) {
    auto row = st->step();
    if (!row) return failure<std::vector<AuditEntry>>(row.error());
    if (!*row) break;
    out.push_back({st->text(0), st->text(1), st->text(2), st->text(3)});
  }
  return out;
}

Result<std::int64_t> Workspace::addPatient(const Patient& p) {
  if (p.pseudonym.empty()) return fail("a patient needs a pseudonymous id");
  auto st = m_db.prepare(
      "INSERT INTO patient(pseudonym, name, birth_year, sex, height_m, leg_length_m, foot_length_m, notes, created) "
      "VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!st) return failure<std::int64_t>(st.error());
  st->bind(1, p.pseudonym).bind(2, p.name).bind(4, p.sex).bind(8, p.notes).bind(9, isoTimestampNow());
  p.birthYear ? st->bind(3, static_cast<std::int64_t>(*p.birthYear)) : st->bindNull(3);
  p.height_m ? st->bind(5, *p.height_m) : st->bindNull(5);
  p.legLength_m ? st->bind(6, *p.legLength_m) : st->bindNull(6);
  p.footLength_m ? st->bind(7, *p.footLength_m) : st->bindNull(7);
  if (auto ok = st->run(); !ok) return failure<std::int64_t>(ok.error());
  const std::int64_t id = m_db.lastInsertId();
  if (auto ok = audit("patient added", p.pseudonym); !ok) return failure<std::int64_t>(ok.error());
  return id;
}

Result<void> Workspace::updatePatient(const Patient& p) {
  if (p.pseudonym.empty()) return fail("a patient needs a pseudonymous id");
  auto st = m_db.prepare(
      "UPDATE patient SET pseudonym = ?, name = ?, birth_year = ?, sex = ?, height_m = ?, leg_length_m = ?, "
      "foot_length_m = ?, notes = ? WHERE id = ?");
  if (!st) return tl::unexpected(st.error());
  st->bind(1, p.pseudonym).bind(2, p.name).bind(4, p.sex).bind(8, p.notes).bind(9, p.id);
  p.birthYear ? st->bind(3, static_cast<std::int64_t>(*p.birthYear)) : st->bindNull(3);
  p.height_m ? st->bind(5, *p.height_m) : st->bindNull(5);
  p.legLength_m ? st->bind(6, *p.legLength_m) : st->bindNull(6);
  p.footLength_m ? st->bind(7, *p.footLength_m) : st->bindNull(7);
  if (auto ok = st->run(); !ok) return ok;
  return audit("patient changed", p.pseudonym);
}

Result<std::vector<Patient>> Workspace::findPatients(const std::string& text) {
  auto st = m_db.prepare(
      "SELECT id, pseudonym, name, birth_year, sex, height_m, leg_length_m, foot_length_m, notes FROM patient "
      "WHERE pseudonym LIKE ?1 OR name LIKE ?1 ORDER BY pseudonym");
  if (!st) return failure<std::vector<Patient>>(st.error());
  st->bind(1, "%" + text + "%");
  std::vector<Patient> out;
  while (true) {
    auto row = st->step();
    if (!row) return failure<std::vector<Patient>>(row.error());
    if (!*row) break;
    Patient p;
    p.id = st->integer(0);
    p.pseudonym = st->text(1);
    p.name = st->text(2);
    if (!st->isNull(3)) p.birthYear = static_cast<int>(st->integer(3));
    p.sex = st->text(4);
    if (!st->isNull(5)) p.height_m = st->real(5);
    if (!st->isNull(6)) p.legLength_m = st->real(6);
    if (!st->isNull(7)) p.footLength_m = st->real(7);
    p.notes = st->text(8);
    out.push_back(p);
  }
  return out;
}

Result<std::optional<Patient>> Workspace::patientByPseudonym(const std::string& pseudonym) {
  auto found = findPatients(pseudonym);
  if (!found) return failure<std::optional<Patient>>(found.error());
  for (const Patient& p : *found) {
    if (p.pseudonym == pseudonym) return std::optional<Patient>(p);
  }
  return std::optional<Patient>();
}

Result<std::int64_t> Workspace::addSession(const SessionRecord& s) {
  auto st = m_db.prepare(
      "INSERT INTO session(patient_id, date, protocol, placement, device, calibration_id) VALUES(?, ?, ?, ?, ?, ?)");
  if (!st) return failure<std::int64_t>(st.error());
  st->bind(1, s.patientId)
      .bind(2, s.date.empty() ? isoTimestampNow() : s.date)
      .bind(3, s.protocol)
      .bind(4, s.placement);
  st->bind(5, s.device);
  s.calibrationId ? st->bind(6, *s.calibrationId) : st->bindNull(6);
  if (auto ok = st->run(); !ok) return failure<std::int64_t>(ok.error());
  const std::int64_t id = m_db.lastInsertId();
  if (auto ok = audit("session added", "patient " + std::to_string(s.patientId) + ", " + s.protocol); !ok) {
    return failure<std::int64_t>(ok.error());
  }
  return id;
}

Result<std::vector<SessionRecord>> Workspace::sessionsOf(std::int64_t patientId) {
  auto st = m_db.prepare(
      "SELECT id, patient_id, date, protocol, placement, device, calibration_id FROM session WHERE patient_id = ? "
      "ORDER BY date");
  if (!st) return failure<std::vector<SessionRecord>>(st.error());
  st->bind(1, patientId);
  std::vector<SessionRecord> out;
  while (true) {
    auto row = st->step();
    if (!row) return failure<std::vector<SessionRecord>>(row.error());
    if (!*row) break;
    SessionRecord s{st->integer(0), st->integer(1), st->text(2), st->text(3), st->text(4), st->text(5), std::nullopt};
    if (!st->isNull(6)) s.calibrationId = st->integer(6);
    out.push_back(s);
  }
  return out;
}

Result<std::vector<StoredAnalysis>> Workspace::analysesOf(std::int64_t sessionId) {
  auto st = m_db.prepare(
      "SELECT id, session_id, algorithm_version, created, result_json FROM analysis WHERE session_id = ? ORDER BY id");
  if (!st) return failure<std::vector<StoredAnalysis>>(st.error());
  st->bind(1, sessionId);
  std::vector<StoredAnalysis> out;
  while (true) {
    auto row = st->step();
    if (!row) return failure<std::vector<StoredAnalysis>>(row.error());
    if (!*row) break;
    out.push_back({st->integer(0), st->integer(1), st->text(2), st->text(3), st->text(4)});
  }
  return out;
}

Result<void> Workspace::storeInterpretation(const Interpretation& interpretation) {
  auto st = m_db.prepare("INSERT INTO interpretation(session_id, clinician, text, written) VALUES(?, ?, ?, ?)");
  if (!st) return tl::unexpected(st.error());
  const std::string written = interpretation.written.empty() ? isoTimestampNow() : interpretation.written;
  st->bind(1, interpretation.sessionId).bind(2, interpretation.clinician).bind(3, interpretation.text).bind(4, written);
  if (auto ok = st->run(); !ok) return ok;
  return audit("interpretation written",
               "session " + std::to_string(interpretation.sessionId) + ", by " +
                   (interpretation.clinician.empty() ? "(no name)" : interpretation.clinician));
}

Result<std::vector<Interpretation>> Workspace::interpretationsOf(std::int64_t sessionId) {
  auto st =
      m_db.prepare("SELECT session_id, clinician, text, written FROM interpretation WHERE session_id = ? ORDER BY id");
  if (!st) return failure<std::vector<Interpretation>>(st.error());
  st->bind(1, sessionId);
  std::vector<Interpretation> out;
  while (true) {
    auto row = st->step();
    if (!row) return failure<std::vector<Interpretation>>(row.error());
    if (!*row) break;
    out.push_back({st->integer(0), st->text(1), st->text(2), st->text(3)});
  }
  return out;
}

Result<std::int64_t> Workspace::beginRecording(std::int64_t sessionId, const std::string& placement,
                                               const std::string& device) {
  auto st = m_db.prepare("INSERT INTO recording(session_id, placement, device, started) VALUES(?, ?, ?, ?)");
  if (!st) return failure<std::int64_t>(st.error());
  if (auto ok = st->bind(1, sessionId).bind(2, placement).bind(3, device).bind(4, isoTimestampNow()).run(); !ok) {
    return failure<std::int64_t>(ok.error());
  }
  return m_db.lastInsertId();
}

Result<void> Workspace::appendSamples(std::int64_t recordingId, const std::vector<DeviceSample>& samples) {
  if (samples.empty()) return {};
  // One transaction per chunk: it is on disk (WAL) when this returns, or not at all.
  if (auto ok = m_db.exec("BEGIN IMMEDIATE;"); !ok) return ok;
  auto st = m_db.prepare(
      "INSERT INTO recording_chunk(recording_id, chunk, samples, data) VALUES(?1, "
      "(SELECT COALESCE(MAX(chunk), -1) + 1 FROM recording_chunk WHERE recording_id = ?1), ?2, ?3)");
  auto count = m_db.prepare("UPDATE recording SET samples = samples + ? WHERE id = ?");
  Result<void> ok =
      st ? st->bind(1, recordingId).bind(2, static_cast<std::int64_t>(samples.size())).bind(3, pack(samples)).run()
         : Result<void>(tl::unexpected(st.error()));
  if (ok && count) ok = count->bind(1, static_cast<std::int64_t>(samples.size())).bind(2, recordingId).run();
  if (!ok) {
    (void)m_db.exec("ROLLBACK;");
    return ok;
  }
  return m_db.exec("COMMIT;");
}

Result<void> Workspace::finishRecording(std::int64_t recordingId) {
  auto st = m_db.prepare("UPDATE recording SET finished = ? WHERE id = ?");
  if (!st) return tl::unexpected(st.error());
  if (auto ok = st->bind(1, isoTimestampNow()).bind(2, recordingId).run(); !ok) return ok;
  return audit("recording finished", std::to_string(recordingId));
}

Result<std::vector<std::int64_t>> Workspace::unfinishedRecordings() {
  auto st = m_db.prepare("SELECT id FROM recording WHERE finished IS NULL ORDER BY id");
  if (!st) return failure<std::vector<std::int64_t>>(st.error());
  std::vector<std::int64_t> out;
  while (true) {
    auto row = st->step();
    if (!row) return failure<std::vector<std::int64_t>>(row.error());
    if (!*row) break;
    out.push_back(st->integer(0));
  }
  return out;
}

Result<void> Workspace::recoverRecording(std::int64_t recordingId) {
  auto st = m_db.prepare("UPDATE recording SET finished = ?, recovered = 1 WHERE id = ? AND finished IS NULL");
  if (!st) return tl::unexpected(st.error());
  if (auto ok = st->bind(1, isoTimestampNow()).bind(2, recordingId).run(); !ok) return ok;
  return audit("recording recovered", std::to_string(recordingId) + " (unfinished at start-up)");
}

Result<std::vector<DeviceSample>> Workspace::recordingSamples(std::int64_t recordingId) {
  auto st = m_db.prepare("SELECT data FROM recording_chunk WHERE recording_id = ? ORDER BY chunk");
  if (!st) return failure<std::vector<DeviceSample>>(st.error());
  st->bind(1, recordingId);
  std::vector<DeviceSample> out;
  while (true) {
    auto row = st->step();
    if (!row) return failure<std::vector<DeviceSample>>(row.error());
    if (!*row) break;
    unpack(st->blob(0), out);
  }
  return out;
}

Result<std::int64_t> Workspace::storeAnalysis(std::int64_t sessionId, std::optional<std::int64_t> recordingId,
                                              const std::string& resultJson, const std::string& algorithmVersion) {
  auto st = m_db.prepare(
      "INSERT INTO analysis(session_id, recording_id, algorithm_version, created, result_json) VALUES(?, ?, ?, ?, ?)");
  if (!st) return failure<std::int64_t>(st.error());
  st->bind(1, sessionId).bind(3, algorithmVersion).bind(4, isoTimestampNow()).bind(5, resultJson);
  recordingId ? st->bind(2, *recordingId) : st->bindNull(2);
  if (auto ok = st->run(); !ok) return failure<std::int64_t>(ok.error());
  const std::int64_t id = m_db.lastInsertId();
  if (auto ok = audit("analysis stored", "session " + std::to_string(sessionId) + ", algorithm " + algorithmVersion);
      !ok) {
    return failure<std::int64_t>(ok.error());
  }
  return id;
}

Result<std::int64_t> Workspace::storeCalibration(const std::string& device, const std::string& calibrationJson) {
  auto st = m_db.prepare("INSERT INTO calibration(device, created, calibration_json) VALUES(?, ?, ?)");
  if (!st) return failure<std::int64_t>(st.error());
  if (auto ok = st->bind(1, device).bind(2, isoTimestampNow()).bind(3, calibrationJson).run(); !ok) {
    return failure<std::int64_t>(ok.error());
  }
  const std::int64_t id = m_db.lastInsertId();
  if (auto ok = audit("calibration stored", device); !ok) return failure<std::int64_t>(ok.error());
  return id;
}

Result<std::vector<std::string>> Workspace::calibrationsOf(const std::string& device) {
  auto st = m_db.prepare("SELECT calibration_json FROM calibration WHERE device = ? ORDER BY id");
  if (!st) return failure<std::vector<std::string>>(st.error());
  st->bind(1, device);
  std::vector<std::string> out;
  while (true) {
    auto row = st->step();
    if (!row) return failure<std::vector<std::string>>(row.error());
    if (!*row) break;
    out.push_back(st->text(0));
  }
  return out;
}

Result<std::optional<Calibration>> Workspace::latestCalibration(const std::string& device,
                                                                const std::string& notAfter) {
  // ISO-8601 UTC timestamps of one format order as text.
  auto st = m_db.prepare(notAfter.empty()
                             ? "SELECT calibration_json FROM calibration WHERE device = ? ORDER BY id DESC LIMIT 1"
                             : "SELECT calibration_json FROM calibration WHERE device = ? AND created <= ? "
                               "ORDER BY id DESC LIMIT 1");
  if (!st) return failure<std::optional<Calibration>>(st.error());
  st->bind(1, device);
  if (!notAfter.empty()) st->bind(2, notAfter);
  auto row = st->step();
  if (!row) return failure<std::optional<Calibration>>(row.error());
  if (!*row) return std::optional<Calibration>{};
  auto calibration = parseCalibrationJson(st->text(0), m_db.file() + " (calibration of " + device + ")");
  if (!calibration) return failure<std::optional<Calibration>>(calibration.error());
  return std::optional<Calibration>(std::move(*calibration));
}

namespace {

// "0.4.1" -> "0.4": what a fitted model depends on. A patch version changes only what no fitted model reads
// (0.4.1 and 0.4.2: the foot's height; 0.4.3: no heading from an uncalibrated or disturbed magnetometer;
// 0.4.4: a foot's turn paused for a stride is one turn; 0.4.5: a slow walk's foot-flats and a stance's rolling;
// 0.4.6: a frail walk's swing is no foot-flat, and its thigh's slow swings are found; 0.4.7: a foot that
// stands stays where it stands, the heading updates leave the strides alone; 0.4.8: a lower-back loading
// peak rises from its trough; 0.4.9: a stride that lost samples in its swing is low quality; 0.4.10: the lower
// back's turning steps from the weight transfers, its sides from their directions; the foot's, the legs' and
// the lower back's strides, not how a model is fitted to them).
std::string majorMinor(std::string_view version) {
  const std::size_t first = version.find('.');
  return std::string(first == std::string_view::npos ? version : version.substr(0, version.find('.', first + 1)));
}

}  // namespace

bool fittedByThisAlgorithm(const GaitModel& model) {
  return model.algorithmVersion != kAlgorithmNotRecorded && !model.algorithmVersion.empty() &&
         majorMinor(model.algorithmVersion) == majorMinor(algorithmVersion());
}

std::optional<std::string> fittingAlgorithm(const GaitModel& model) {
  if (model.algorithmVersion.empty() || model.algorithmVersion == kAlgorithmNotRecorded) return std::nullopt;
  return model.algorithmVersion;
}

Result<std::int64_t> Workspace::storeGaitModel(const GaitModel& m) {
  auto st = m_db.prepare(
      "INSERT INTO gait_model(patient_id, placement, length_model, k, distance_m, source, fitted, slope_m_per_mps, "
      "intercept_m, r2, algorithm_version) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!st) return failure<std::int64_t>(st.error());
  st->bind(1, m.patientId).bind(2, m.placement).bind(3, m.lengthModel).bind(4, m.k).bind(5, m.distance_m);
  st->bind(6, m.source).bind(7, m.fitted.empty() ? isoTimestampNow() : m.fitted);
  if (m.speedRegression) {
    st->bind(8, m.speedRegression->slope).bind(9, m.speedRegression->intercept).bind(10, m.speedRegression->r2);
  } else {
    st->bindNull(8).bindNull(9).bindNull(10);
  }
  st->bind(11, m.algorithmVersion.empty() ? std::string(algorithmVersion()) : m.algorithmVersion);
  if (auto ok = st->run(); !ok) return failure<std::int64_t>(ok.error());
  const std::int64_t id = m_db.lastInsertId();
  std::string what = "K " + std::to_string(m.k);
  if (m.speedRegression) {
    what = "L = " + std::to_string(m.speedRegression->slope) + " V + " + std::to_string(m.speedRegression->intercept);
  }
  if (auto ok = audit("gait model stored", "patient " + std::to_string(m.patientId) + ", " + m.placement + ", " + what);
      !ok) {
    return failure<std::int64_t>(ok.error());
  }
  return id;
}

Result<std::optional<GaitModel>> Workspace::latestGaitModel(std::int64_t patientId, const std::string& placement) {
  auto st = m_db.prepare(
      "SELECT id, length_model, k, distance_m, source, fitted, slope_m_per_mps, intercept_m, r2, algorithm_version "
      "FROM gait_model WHERE patient_id = ? AND placement = ? ORDER BY id DESC LIMIT 1");
  if (!st) return failure<std::optional<GaitModel>>(st.error());
  st->bind(1, patientId).bind(2, placement);
  auto row = st->step();
  if (!row) return failure<std::optional<GaitModel>>(row.error());
  if (!*row) return std::optional<GaitModel>{};
  GaitModel m;
  m.id = st->integer(0);
  m.patientId = patientId;
  m.placement = placement;
  m.lengthModel = st->text(1);
  m.k = st->real(2);
  m.distance_m = st->real(3);
  m.source = st->text(4);
  m.fitted = st->text(5);
  if (!st->isNull(6) && !st->isNull(7)) {
    m.speedRegression = SpeedRegression{st->real(6), st->real(7), st->isNull(8) ? 0.0 : st->real(8)};
  }
  m.algorithmVersion = st->text(9);
  return std::optional<GaitModel>(m);
}

Result<nlohmann::ordered_json> Workspace::exportPatient(std::int64_t patientId) {
  auto patients = findPatients();
  if (!patients) return failure<nlohmann::ordered_json>(patients.error());
  const auto it = std::find_if(patients->begin(), patients->end(), [&](const Patient& p) { return p.id == patientId; });
  if (it == patients->end()) return fail("no patient " + std::to_string(patientId), m_db.file());
  const Patient& p = *it;
  auto optional = [](const auto& v) { return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr); };
  nlohmann::ordered_json out = {{"format", "passo-patient-export"},
                                {"version", 1},
                                {"patient",
                                 {{"pseudonym", p.pseudonym},
                                  {"name", p.name},
                                  {"birth_year", optional(p.birthYear)},
                                  {"sex", p.sex},
                                  {"height_m", optional(p.height_m)},
                                  {"leg_length_m", optional(p.legLength_m)},
                                  {"foot_length_m", optional(p.footLength_m)},
                                  {"notes", p.notes}}},
                                {"sessions", nlohmann::ordered_json::array()}};
  auto sessions = sessionsOf(patientId);
  if (!sessions) return failure<nlohmann::ordered_json>(sessions.error());
  for (const SessionRecord& s : *sessions) {
    nlohmann::ordered_json recordings = nlohmann::ordered_json::array();
    auto st = m_db.prepare("SELECT id, placement, device FROM recording WHERE session_id = ? ORDER BY id");
    if (!st) return failure<nlohmann::ordered_json>(st.error());
    st->bind(1, s.id);
    while (true) {
      auto row = st->step();
      if (!row) return failure<nlohmann::ordered_json>(row.error());
      if (!*row) break;
      auto samples = recordingSamples(st->integer(0));
      if (!samples) return failure<nlohmann::ordered_json>(samples.error());
      nlohmann::ordered_json rows = nlohmann::ordered_json::array();
      for (const DeviceSample& d : *samples) {
        const Eigen::Vector3d m = d.mag.value_or(Eigen::Vector3d::Constant(std::nan("")));
        rows.push_back({d.deviceTime_s, d.acc.x(), d.acc.y(), d.acc.z(), d.gyr.x(), d.gyr.y(), d.gyr.z(),
                        d.mag ? nlohmann::ordered_json({m.x(), m.y(), m.z()}) : nlohmann::ordered_json(nullptr),
                        d.seq ? nlohmann::ordered_json(*d.seq) : nlohmann::ordered_json(nullptr)});
      }
      recordings.push_back({{"placement", st->text(1)}, {"device", st->text(2)}, {"samples", rows}});
    }
    auto stored = analysesOf(s.id);  // the session's analyses (the latest is its visit)
    if (!stored) return failure<nlohmann::ordered_json>(stored.error());
    nlohmann::ordered_json analyses = nlohmann::ordered_json::array();
    for (const StoredAnalysis& a : *stored) {
      analyses.push_back(
          {{"algorithm_version", a.algorithmVersion}, {"created", a.created}, {"result_json", a.resultJson}});
    }
    auto written = interpretationsOf(s.id);  // oldest first: the latest stays the latest on import
    if (!written) return failure<nlohmann::ordered_json>(written.error());
    nlohmann::ordered_json interpretations = nlohmann::ordered_json::array();
    for (const Interpretation& i : *written) {
      interpretations.push_back({{"clinician", i.clinician}, {"text", i.text}, {"written", i.written}});
    }
    out["sessions"].push_back({{"date", s.date},
                               {"protocol", s.protocol},
                               {"placement", s.placement},
                               {"device", s.device},
                               {"recordings", recordings},
                               {"analyses", analyses},
                               {"interpretations", interpretations}});
  }
  // The personal stride-length models, every one (oldest first: the latest stays the latest on import).
  auto models = m_db.prepare(
      "SELECT placement, length_model, k, distance_m, source, fitted, slope_m_per_mps, intercept_m, r2, "
      "algorithm_version FROM gait_model "
      "WHERE patient_id = ? ORDER BY id");
  if (!models) return failure<nlohmann::ordered_json>(models.error());
  models->bind(1, patientId);
  out["gait_models"] = nlohmann::ordered_json::array();
  while (true) {
    auto row = models->step();
    if (!row) return failure<nlohmann::ordered_json>(row.error());
    if (!*row) break;
    nlohmann::ordered_json model = {{"placement", models->text(0)}, {"length_model", models->text(1)},
                                    {"k", models->real(2)},         {"distance_m", models->real(3)},
                                    {"source", models->text(4)},    {"fitted", models->text(5)}};
    if (!models->isNull(6) && !models->isNull(7)) {
      model["slope_m_per_mps"] = models->real(6);
      model["intercept_m"] = models->real(7);
      model["r2"] = models->isNull(8) ? 0.0 : models->real(8);
    }
    model["algorithm_version"] = models->text(9);
    out["gait_models"].push_back(model);
  }
  (void)audit("patient exported", p.pseudonym);
  return out;
}

namespace {

// A patient export read whole before anything is written: a malformed one changes nothing.
struct ImportedRecording {
  std::string placement, device;
  std::vector<DeviceSample> samples;
};
struct ImportedAnalysis {
  std::string algorithmVersion, created, resultJson;
};
struct ImportedSession {
  SessionRecord session;
  std::vector<ImportedRecording> recordings;
  std::vector<ImportedAnalysis> analyses;
  std::vector<Interpretation> interpretations;
};
struct ImportedPatient {
  Patient patient;
  std::vector<ImportedSession> sessions;
  std::vector<GaitModel> models;
};

Result<ImportedPatient> readPatientExport(const nlohmann::ordered_json& in) {
  if (!in.is_object() || in.value("format", "") != "passo-patient-export") return fail("not a Passo patient export");
  try {
    ImportedPatient out;
    const auto& j = in.at("patient");
    Patient& p = out.patient;
    p.pseudonym = j.at("pseudonym").get<std::string>();
    p.name = j.value("name", "");
    // Optional fields may be absent or null (a const json's [] on an absent key is undefined behaviour).
    auto given = [&](const char* key) { return j.contains(key) && !j.at(key).is_null(); };
    if (given("birth_year")) p.birthYear = j.at("birth_year").get<int>();
    p.sex = j.value("sex", "");
    if (given("height_m")) p.height_m = j.at("height_m").get<double>();
    if (given("leg_length_m")) p.legLength_m = j.at("leg_length_m").get<double>();
    if (given("foot_length_m")) p.footLength_m = j.at("foot_length_m").get<double>();
    p.notes = j.value("notes", "");
    for (const auto& s : in.at("sessions")) {
      ImportedSession session;
      session.session = {0,
                         0,
                         s.at("date").get<std::string>(),
                         s.at("protocol").get<std::string>(),
                         s.value("placement", ""),
                         s.value("device", ""),
                         std::nullopt};
      for (const auto& r : s.at("recordings")) {
        ImportedRecording recording{r.value("placement", ""), r.value("device", ""), {}};
        for (const auto& row : r.at("samples")) {
          DeviceSample d;
          d.deviceTime_s = row.at(0).get<double>();
          d.acc = Eigen::Vector3d(row.at(1).get<double>(), row.at(2).get<double>(), row.at(3).get<double>());
          d.gyr = Eigen::Vector3d(row.at(4).get<double>(), row.at(5).get<double>(), row.at(6).get<double>());
          if (!row.at(7).is_null())
            d.mag = Eigen::Vector3d(row[7].at(0).get<double>(), row[7].at(1).get<double>(), row[7].at(2).get<double>());
          if (!row.at(8).is_null()) d.seq = row[8].get<std::uint64_t>();
          recording.samples.push_back(d);
        }
        session.recordings.push_back(std::move(recording));
      }
      // The session's stored analyses (its visit), from an export that has them.
      for (const auto& a : s.value("analyses", nlohmann::ordered_json::array())) {
        session.analyses.push_back({a.at("algorithm_version").get<std::string>(), a.at("created").get<std::string>(),
                                    a.at("result_json").get<std::string>()});
      }
      for (const auto& i : s.value("interpretations", nlohmann::ordered_json::array())) {
        session.interpretations.push_back(
            {0, i.value("clinician", ""), i.at("text").get<std::string>(), i.at("written").get<std::string>()});
      }
      out.sessions.push_back(std::move(session));
    }
    for (const auto& m : in.value("gait_models", nlohmann::ordered_json::array())) {
      GaitModel model;
      model.placement = m.at("placement").get<std::string>();
      model.lengthModel = m.value("length_model", "");
      model.k = m.at("k").get<double>();
      model.distance_m = m.value("distance_m", 0.0);
      model.source = m.value("source", "");
      model.fitted = m.value("fitted", "");  // when it was fitted, not when it moved
      // By which analysis; not recorded (an export from before it was kept, or of a model stored before)
      // must not become this one's.
      const std::string by = m.value("algorithm_version", std::string());
      model.algorithmVersion = by.empty() ? std::string(kAlgorithmNotRecorded) : by;
      if (m.contains("slope_m_per_mps")) {
        model.speedRegression = SpeedRegression{m.at("slope_m_per_mps").get<double>(),
                                                m.at("intercept_m").get<double>(), m.value("r2", 0.0)};
      }
      out.models.push_back(model);
    }
    return out;
  } catch (const nlohmann::json::exception& e) {
    return fail(std::string("the patient export is malformed: ") + e.what());
  }
}

}  // namespace

Result<std::int64_t> Workspace::importPatient(const nlohmann::ordered_json& in) {
  auto imported = readPatientExport(in);
  if (!imported) return failure<std::int64_t>(imported.error());
  auto existing = patientByPseudonym(imported->patient.pseudonym);
  if (!existing) return failure<std::int64_t>(existing.error());
  if (*existing) {
    return fail("a patient '" + imported->patient.pseudonym + "' is already in this workspace: nothing imported",
                m_db.file());
  }
  auto patientId = addPatient(imported->patient);
  if (!patientId) return patientId;
  for (ImportedSession& s : imported->sessions) {
    s.session.patientId = *patientId;
    auto sessionId = addSession(s.session);
    if (!sessionId) return sessionId;
    for (const ImportedRecording& r : s.recordings) {
      auto recordingId = beginRecording(*sessionId, r.placement, r.device);
      if (!recordingId) return recordingId;
      if (auto ok = appendSamples(*recordingId, r.samples); !ok) return failure<std::int64_t>(ok.error());
      if (auto ok = finishRecording(*recordingId); !ok) return failure<std::int64_t>(ok.error());
    }
    for (const ImportedAnalysis& a : s.analyses) {
      auto st = m_db.prepare(
          "INSERT INTO analysis(session_id, recording_id, algorithm_version, created, result_json) "
          "VALUES(?, NULL, ?, ?, ?)");
      if (!st) return failure<std::int64_t>(st.error());
      if (auto ok = st->bind(1, *sessionId).bind(2, a.algorithmVersion).bind(3, a.created).bind(4, a.resultJson).run();
          !ok) {
        return failure<std::int64_t>(ok.error());
      }
    }
    for (Interpretation& i : s.interpretations) {
      i.sessionId = *sessionId;
      if (auto ok = storeInterpretation(i); !ok) return failure<std::int64_t>(ok.error());
    }
  }
  for (GaitModel& model : imported->models) {
    model.patientId = *patientId;
    if (auto ok = storeGaitModel(model); !ok) return failure<std::int64_t>(ok.error());
  }
  (void)audit("patient imported", imported->patient.pseudonym);
  return patientId;
}

}  // namespace passo
