// The workspace on a real SQLite file: schema and WAL, patients and sessions, recordings in chunks that
// survive a crash, results, calibrations per unit, the append-only audit log, export and import.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "estimation/version.h"
#include "io/workspace.h"

namespace passo {

namespace {

struct TempDir {
  std::filesystem::path path;
  TempDir()
      : path(std::filesystem::temp_directory_path() /
             ("passo_ws_" + std::to_string(::getpid()) + "_" + std::to_string(counter++))) {
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  static inline int counter = 0;
};

// The patient's latest gait model of a placement after an export into a new workspace and back in.
std::optional<GaitModel> modelAfterExportImport(Workspace& ws, std::int64_t patientId, const std::string& placement,
                                                const std::filesystem::path& otherFile) {
  auto exported = ws.exportPatient(patientId);
  EXPECT_TRUE(exported);
  auto target = Workspace::open(otherFile.string());
  EXPECT_TRUE(target);
  if (!exported || !target) return std::nullopt;
  auto imported = target->importPatient(*exported);
  EXPECT_TRUE(imported) << imported.error().describe();
  if (!imported) return std::nullopt;
  auto moved = target->latestGaitModel(*imported, placement);
  return moved ? *moved : std::nullopt;
}

std::vector<DeviceSample> samples(int n, int offset) {
  std::vector<DeviceSample> out;
  for (int i = 0; i < n; ++i) {
    DeviceSample s;
    s.deviceTime_s = (offset + i) * 0.005;
    s.seq = static_cast<std::uint64_t>(offset + i);
    s.acc = Eigen::Vector3d(0.1 * i, 0.2, 9.81);
    s.gyr = Eigen::Vector3d(0.01, -0.02 * i, 0.03);
    if (i % 2 == 0) s.mag = Eigen::Vector3d(20, -5, -40 + i);
    out.push_back(s);
  }
  return out;
}

}  // namespace

TEST(Workspace, CreatesTheSchemaInWalMode) {
  TempDir dir;
  const std::string file = (dir.path / "workspace.sqlite").string();
  auto ws = Workspace::open(file);
  ASSERT_TRUE(ws) << ws.error().describe();
  EXPECT_EQ(ws->schemaVersion(), Workspace::kSchemaVersion);
  auto db = SqliteDb::open(file);
  auto mode = db->prepare("PRAGMA journal_mode");
  ASSERT_TRUE(mode);
  ASSERT_TRUE(*mode->step());
  EXPECT_EQ(mode->text(0), "wal");
  // Opening again migrates nothing and keeps the version.
  auto again = Workspace::open(file);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->schemaVersion(), Workspace::kSchemaVersion);
}

// A version-1 workspace (before the gait models) gains the table and keeps its patients.
TEST(Workspace, MigratesVersionOneAndStoresGaitModels) {
  TempDir dir;
  const std::string file = (dir.path / "w.sqlite").string();
  {
    auto ws = Workspace::open(file);
    ASSERT_TRUE(ws);
    Patient p;
    p.pseudonym = "P-7";
    ASSERT_TRUE(ws->addPatient(p));
  }
  {  // back to version 1, as a workspace of the previous release would be
    auto db = SqliteDb::open(file);
    ASSERT_TRUE(db->exec("DROP TABLE interpretation; DROP TABLE gait_model; PRAGMA user_version=1;"));
  }
  auto ws = Workspace::open(file);
  ASSERT_TRUE(ws) << ws.error().describe();
  EXPECT_EQ(ws->schemaVersion(), Workspace::kSchemaVersion);
  auto patients = ws->findPatients("P-7");
  ASSERT_TRUE(patients);
  ASSERT_EQ(patients->size(), 1u);
  const std::int64_t id = patients->front().id;
  auto none = ws->latestGaitModel(id, "waist");
  ASSERT_TRUE(none);
  EXPECT_FALSE(none->has_value());
  GaitModel m;
  m.patientId = id;
  m.placement = "waist";
  m.lengthModel = "pendulum";
  m.k = 1.04;
  m.distance_m = 10;
  ASSERT_TRUE(ws->storeGaitModel(m));
  m.k = 0.97;  // a later calibration walk wins
  ASSERT_TRUE(ws->storeGaitModel(m));
  auto latest = ws->latestGaitModel(id, "waist");
  ASSERT_TRUE(latest);
  ASSERT_TRUE(latest->has_value());
  EXPECT_DOUBLE_EQ((*latest)->k, 0.97);
  auto other = ws->latestGaitModel(id, "shank_left");
  ASSERT_TRUE(other);
  EXPECT_FALSE(other->has_value());
  // They travel with the patient's export.
  auto moved = modelAfterExportImport(*ws, id, "waist", dir.path / "other.sqlite");
  ASSERT_TRUE(moved);
  EXPECT_DOUBLE_EQ(moved->k, 0.97);
}

// A version-2 workspace (constants only) gains the speed regression's columns and keeps its constants;
// the regression is stored, read back as the latest of its placement and travels with the export.
TEST(Workspace, MigratesVersionTwoAndStoresASpeedRegression) {
  TempDir dir;
  const std::string file = (dir.path / "w.sqlite").string();
  std::int64_t id = 0;
  {
    auto ws = Workspace::open(file);
    ASSERT_TRUE(ws);
    Patient p;
    p.pseudonym = "P-8";
    auto added = ws->addPatient(p);
    ASSERT_TRUE(added);
    id = *added;
    GaitModel k;
    k.patientId = id;
    k.placement = "shank_right";
    k.lengthModel = "pendulum";
    k.k = 0.91;
    k.distance_m = 10;
    ASSERT_TRUE(ws->storeGaitModel(k));
  }
  {  // back to version 2, as a workspace of the previous release would be
    auto db = SqliteDb::open(file);
    ASSERT_TRUE(
        db->exec("DROP TABLE interpretation; ALTER TABLE gait_model DROP COLUMN slope_m_per_mps; ALTER TABLE "
                 "gait_model DROP COLUMN "
                 "intercept_m; ALTER TABLE gait_model DROP COLUMN r2; ALTER TABLE gait_model DROP COLUMN "
                 "algorithm_version; PRAGMA user_version=2;"));
  }
  auto ws = Workspace::open(file);
  ASSERT_TRUE(ws) << ws.error().describe();
  EXPECT_EQ(ws->schemaVersion(), Workspace::kSchemaVersion);
  auto constant = ws->latestGaitModel(id, "shank_right");
  ASSERT_TRUE(constant && constant->has_value());
  EXPECT_DOUBLE_EQ((*constant)->k, 0.91);
  EXPECT_FALSE((*constant)->speedRegression);
  GaitModel r;
  r.patientId = id;
  r.placement = "shank_right";
  r.lengthModel = "speed-regression";
  r.distance_m = 30;
  r.speedRegression = SpeedRegression{0.44, 0.78, 0.99};
  ASSERT_TRUE(ws->storeGaitModel(r));
  auto latest = ws->latestGaitModel(id, "shank_right");
  ASSERT_TRUE(latest && latest->has_value());
  ASSERT_TRUE((*latest)->speedRegression);
  EXPECT_DOUBLE_EQ((*latest)->speedRegression->slope, 0.44);
  EXPECT_DOUBLE_EQ((*latest)->speedRegression->intercept, 0.78);
  EXPECT_DOUBLE_EQ((*latest)->speedRegression->r2, 0.99);
  auto moved = modelAfterExportImport(*ws, id, "shank_right", dir.path / "other.sqlite");
  ASSERT_TRUE(moved);
  ASSERT_TRUE(moved->speedRegression);
  EXPECT_DOUBLE_EQ(moved->speedRegression->intercept, 0.78);
  EXPECT_EQ(moved->fitted, (*latest)->fitted);  // when it was fitted, not when it moved
}

// A version-3 workspace gains the algorithm that fitted each model: those stored before read back as not
// recorded, and are not this algorithm's; a model stored now is; both travel with the export.
TEST(Workspace, ModelsKeepTheAlgorithmThatFittedThem) {
  TempDir dir;
  const std::string file = (dir.path / "w.sqlite").string();
  std::int64_t id = 0;
  {
    auto ws = Workspace::open(file);
    ASSERT_TRUE(ws);
    Patient p;
    p.pseudonym = "P-9";
    auto added = ws->addPatient(p);
    ASSERT_TRUE(added);
    id = *added;
    GaitModel k;
    k.patientId = id;
    k.placement = "waist";
    k.lengthModel = "pendulum";
    k.k = 1.04;
    k.distance_m = 10;
    ASSERT_TRUE(ws->storeGaitModel(k));
  }
  {  // back to version 3, as a workspace of the previous release would be
    auto db = SqliteDb::open(file);
    ASSERT_TRUE(
        db->exec("DROP TABLE interpretation; ALTER TABLE gait_model DROP COLUMN algorithm_version; "
                 "PRAGMA user_version=3;"));
  }
  auto ws = Workspace::open(file);
  ASSERT_TRUE(ws) << ws.error().describe();
  EXPECT_EQ(ws->schemaVersion(), Workspace::kSchemaVersion);
  auto old = ws->latestGaitModel(id, "waist");
  ASSERT_TRUE(old && old->has_value());
  EXPECT_EQ((*old)->algorithmVersion, "");
  EXPECT_FALSE(fittedByThisAlgorithm(**old));
  auto movedOld = modelAfterExportImport(*ws, id, "waist", dir.path / "old.sqlite");
  ASSERT_TRUE(movedOld);
  EXPECT_FALSE(fittedByThisAlgorithm(*movedOld));  // an export does not make it this algorithm's
  GaitModel now = **old;
  now.algorithmVersion.clear();
  now.fitted.clear();
  now.k = 1.06;
  ASSERT_TRUE(ws->storeGaitModel(now));
  auto latest = ws->latestGaitModel(id, "waist");
  ASSERT_TRUE(latest && latest->has_value());
  EXPECT_EQ((*latest)->algorithmVersion, std::string(algorithmVersion()));
  EXPECT_TRUE(fittedByThisAlgorithm(**latest));
  auto moved = modelAfterExportImport(*ws, id, "waist", dir.path / "new.sqlite");
  ASSERT_TRUE(moved);
  EXPECT_TRUE(fittedByThisAlgorithm(*moved));
  // A patch version changes nothing a model is fitted on (0.4.1: the foot's height); a minor one may.
  GaitModel patch = *moved;
  const std::string current(algorithmVersion());
  patch.algorithmVersion = current.substr(0, current.rfind('.')) + ".0";
  EXPECT_TRUE(fittedByThisAlgorithm(patch)) << patch.algorithmVersion;
  patch.algorithmVersion = "0.3.0";
  EXPECT_FALSE(fittedByThisAlgorithm(patch));
}

TEST(Workspace, RefusesANewerSchema) {
  TempDir dir;
  const std::string file = (dir.path / "w.sqlite").string();
  {
    auto db = SqliteDb::open(file);
    ASSERT_TRUE(db->exec("PRAGMA user_version=99;"));
  }
  auto ws = Workspace::open(file);
  ASSERT_FALSE(ws);
  EXPECT_NE(ws.error().message.find("newer Passo"), std::string::npos);
}

TEST(Workspace, PatientsSessionsAndTheAuditLog) {
  TempDir dir;
  auto ws = Workspace::open((dir.path / "w.sqlite").string());
  Patient p;
  p.pseudonym = "PD-0042";
  p.name = "Maria Rossi";
  p.birthYear = 1951;
  p.sex = "female";
  p.height_m = 1.62;
  p.legLength_m = 0.83;
  auto id = ws->addPatient(p);
  ASSERT_TRUE(id) << id.error().describe();
  EXPECT_FALSE(ws->addPatient(p)) << "pseudonyms are unique";
  auto found = ws->findPatients("Rossi");
  ASSERT_TRUE(found);
  ASSERT_EQ(found->size(), 1u);
  EXPECT_EQ(found->front().birthYear, 1951);
  EXPECT_EQ(found->front().legLength_m, 0.83);
  EXPECT_FALSE(found->front().footLength_m.has_value());
  auto session = ws->addSession({0, *id, "2026-12-13T10:00:00Z", "10 m walk", "foot_right", "imu-7", std::nullopt});
  ASSERT_TRUE(session);
  auto sessions = ws->sessionsOf(*id);
  ASSERT_EQ(sessions->size(), 1u);
  EXPECT_EQ(sessions->front().protocol, "10 m walk");

  auto log = ws->auditLog();
  ASSERT_TRUE(log);
  ASSERT_GE(log->size(), 2u);
  EXPECT_EQ(log->front().action, "patient added");
  EXPECT_FALSE(log->front().user.empty());
  // Append-only: the database itself refuses changes to history.
  auto db = SqliteDb::open(ws->path());
  auto changed = db->exec("UPDATE audit SET action = 'nothing happened'");
  ASSERT_FALSE(changed);
  EXPECT_NE(changed.error().message.find("append-only"), std::string::npos);
  EXPECT_FALSE(db->exec("DELETE FROM audit"));
}

// A clinician's interpretation is kept with its session, every version of it, and each one written is in the
// audit log; a workspace of the previous release (schema 4) gains the table.
TEST(Workspace, KeepsEveryInterpretationOfASession) {
  TempDir dir;
  const std::string file = (dir.path / "w.sqlite").string();
  std::int64_t session = 0;
  {
    auto ws = Workspace::open(file);
    auto patient =
        ws->addPatient(Patient{0, "P-9", "", std::nullopt, "", std::nullopt, std::nullopt, std::nullopt, ""});
    session = *ws->addSession({0, *patient, "2026-12-15T09:00:00Z", "10 m walk", "foot_right", "", std::nullopt});
  }
  {  // back to version 4, as a workspace of the previous release would be
    auto db = SqliteDb::open(file);
    ASSERT_TRUE(db->exec("DROP TABLE interpretation; PRAGMA user_version=4;"));
  }
  auto ws = Workspace::open(file);
  ASSERT_TRUE(ws) << ws.error().describe();
  EXPECT_EQ(ws->schemaVersion(), Workspace::kSchemaVersion);
  EXPECT_TRUE(ws->interpretationsOf(session)->empty());
  ASSERT_TRUE(ws->storeInterpretation({session, "Dr B. Weber", "Antalgic gait, left.", ""}));
  ASSERT_TRUE(ws->storeInterpretation({session, "", "Antalgic gait, left; stance 64 %.", ""}));
  auto written = ws->interpretationsOf(session);
  ASSERT_EQ(written->size(), 2u);
  EXPECT_EQ(written->back().text, "Antalgic gait, left; stance 64 %.");
  EXPECT_FALSE(written->back().written.empty());  // dated now
  EXPECT_TRUE(ws->interpretationsOf(session + 1)->empty());
  auto log = ws->auditLog();
  const auto entries = std::count_if(log->begin(), log->end(), [&](const AuditEntry& e) {
    return e.action == "interpretation written" && e.details.starts_with("session " + std::to_string(session));
  });
  EXPECT_EQ(entries, 2);
  EXPECT_EQ(log->back().details, "session " + std::to_string(session) + ", by (no name)");
}

TEST(Workspace, AnUnfinishedRecordingIsRecoveredWhole) {
  TempDir dir;
  const std::string file = (dir.path / "w.sqlite").string();
  std::int64_t recording = 0;
  {
    auto ws = Workspace::open(file);
    auto patient = ws->addPatient(Patient{0, "X1", "", std::nullopt, "", std::nullopt, std::nullopt, std::nullopt, ""});
    auto session = ws->addSession({0, *patient, "", "free walk", "foot_left", "sim", std::nullopt});
    recording = *ws->beginRecording(*session, "foot_left", "sim");
    ASSERT_TRUE(ws->appendSamples(recording, samples(100, 0)));
    ASSERT_TRUE(ws->appendSamples(recording, samples(50, 100)));
    // ... and the program dies here: no finishRecording.
  }
  auto ws = Workspace::open(file);
  auto unfinished = ws->unfinishedRecordings();
  ASSERT_TRUE(unfinished);
  ASSERT_EQ(*unfinished, std::vector<std::int64_t>{recording});
  ASSERT_TRUE(ws->recoverRecording(recording));
  EXPECT_TRUE(ws->unfinishedRecordings()->empty());
  auto back = ws->recordingSamples(recording);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->size(), 150u);
  EXPECT_EQ(*back->at(120).seq, 120u);
  EXPECT_EQ(back->at(120).gyr, samples(50, 100)[20].gyr);
  EXPECT_TRUE(back->at(0).mag.has_value());
  EXPECT_FALSE(back->at(1).mag.has_value());
  EXPECT_EQ(ws->auditLog()->back().action, "recording recovered");
}

TEST(Workspace, ResultsCalibrationsAndExportImport) {
  TempDir dir;
  auto a = Workspace::open((dir.path / "a.sqlite").string());
  auto patient = a->addPatient(Patient{0, "P-7", "Anna", 1980, "female", 1.70, 0.9, 0.25, "knee surgery 2025"});
  auto session =
      a->addSession({0, *patient, "2026-12-01T09:00:00Z", "6-minute walk", "foot_right", "imu-3", std::nullopt});
  auto recording = a->beginRecording(*session, "foot_right", "imu-3");
  ASSERT_TRUE(a->appendSamples(*recording, samples(40, 0)));
  ASSERT_TRUE(a->finishRecording(*recording));
  ASSERT_TRUE(a->storeAnalysis(*session, *recording, "{\"format\": \"passo-analysis\"}", "0.1.0"));
  ASSERT_TRUE(a->storeInterpretation({*session, "Dr A. Rossi", "Slow, symmetric gait.", "2026-12-01T10:00:00Z"}));
  ASSERT_TRUE(a->storeInterpretation({*session, "Dr A. Rossi", "Slow, symmetric gait; review in 3 months.", ""}));
  ASSERT_TRUE(a->storeCalibration("imu-3", "{\"created\": \"first\"}"));
  ASSERT_TRUE(a->storeCalibration("imu-3", "{\"created\": \"second\"}"));
  auto cals = a->calibrationsOf("imu-3");
  ASSERT_EQ(cals->size(), 2u);
  EXPECT_EQ(cals->front(), "{\"created\": \"first\"}");  // oldest first, to compare with the latest

  auto exported = a->exportPatient(*patient);
  ASSERT_TRUE(exported) << exported.error().describe();
  auto b = Workspace::open((dir.path / "b.sqlite").string());
  auto imported = b->importPatient(*exported);
  ASSERT_TRUE(imported) << imported.error().describe();
  auto people = b->findPatients("P-7");
  ASSERT_EQ(people->size(), 1u);
  EXPECT_EQ(people->front().notes, "knee surgery 2025");
  auto sessions = b->sessionsOf(*imported);
  ASSERT_EQ(sessions->size(), 1u);
  EXPECT_EQ(sessions->front().protocol, "6-minute walk");
  // The session's analysis (its visit) travels with it, dated when it was made.
  auto moved = b->analysesOf(sessions->front().id);
  ASSERT_TRUE(moved);
  ASSERT_EQ(moved->size(), 1u);
  EXPECT_EQ(moved->front().resultJson, "{\"format\": \"passo-analysis\"}");
  EXPECT_EQ(moved->front().created, a->analysesOf(*session)->front().created);
  // And its interpretations, the earlier one too, each dated when it was written.
  auto written = b->interpretationsOf(sessions->front().id);
  ASSERT_TRUE(written);
  ASSERT_EQ(written->size(), 2u);
  EXPECT_EQ(written->front().written, "2026-12-01T10:00:00Z");
  EXPECT_EQ(written->back().text, "Slow, symmetric gait; review in 3 months.");
  EXPECT_EQ(written->back().clinician, "Dr A. Rossi");
  EXPECT_EQ(written->back().written, a->interpretationsOf(*session)->back().written);
  EXPECT_FALSE(b->importPatient(nlohmann::ordered_json{{"format", "other"}}));
  // Read whole before anything is written: a pseudonym already there, or an export cut in its last
  // recording, leaves the workspace as it was.
  const auto sessionCount = [&] { return b->sessionsOf(*imported)->size(); };
  auto again = b->importPatient(*exported);
  EXPECT_FALSE(again);
  EXPECT_EQ(sessionCount(), 1u);
  nlohmann::ordered_json cut = *exported;
  cut["patient"]["pseudonym"] = "P-8";
  cut["sessions"][0]["recordings"][0]["samples"].back() = nlohmann::ordered_json::array({0.1, 1.0});
  auto broken = b->importPatient(cut);
  ASSERT_FALSE(broken);
  EXPECT_NE(broken.error().message.find("malformed"), std::string::npos) << broken.error().message;
  EXPECT_TRUE(b->findPatients("P-8")->empty());
}

}  // namespace passo
