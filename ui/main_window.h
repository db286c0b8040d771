#pragma once

#include <QMainWindow>

#include <memory>

#include "recording_pair.h"

class QListWidget;
class QStackedWidget;

namespace passo {

class CalibrationPage;
class PatientPage;
class RecordingPage;
class ReportPage;
class ReviewPage;
class Workspace;
struct CsvMapping;
struct Recording;

// The main window: the clinician's workflow on the left, the current step's page on the right,
// a status bar below.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a recording in Review and shows that step; errors go to a message box and the status bar. The
  // file of a walk recorded with two sensors brings the other's (recording_pair.h): a shank's thigh joins
  // it (the double-segment model), the other foot is compared with the first (left-right symmetry).
  bool openRecording(const QString& path);
  // A walk just recorded: the first sensor's file in Review with its pair; a second sensor Review does not
  // pair is named for opening next.
  void openRecordedWalk(const QString& path);
  // One sensor of an APDM or Xsens export (its label; empty when it holds one) written as a Passo recording
  // into the workspace's recordings folder and opened in Review. `rateHz` 0: the export's own. On failure
  // `error` says why (no message box: chooseExport shows it).
  bool importExport(const QString& path, const QString& sensor, double rateHz, QString* error);
  // A CSV of another layout read through `mapping` (io/mapped_csv.h), worn at `placement` (empty: not
  // known), written as a Passo recording into the recordings folder and opened in Review; `error` as above.
  bool importMappedCsv(const QString& path, const CsvMapping& mapping, const QString& placement, QString* error);
  // The patient chosen on the Patient & session page, with everything of theirs, as one JSON file for
  // another clinic's workspace (Workspace::exportPatient); and such a file into this workspace as a new
  // patient, who is then listed. On failure `error` says why; nothing is written.
  bool exportPatient(const QString& path, QString* error);
  bool importPatient(const QString& path, QString* error);
  void showStep(int index);

  [[nodiscard]] QListWidget* workflowList() const { return m_steps; }
  [[nodiscard]] ReviewPage* reviewPage() const { return m_review; }
  [[nodiscard]] ReportPage* reportPage() const { return m_report; }
  [[nodiscard]] RecordingPage* recordingPage() const { return m_recording; }
  [[nodiscard]] PatientPage* patientPage() const { return m_patients; }
  [[nodiscard]] CalibrationPage* calibrationPage() const { return m_calibration; }
  [[nodiscard]] Workspace* workspace() const { return m_workspace.get(); }
  [[nodiscard]] int currentStep() const;

 private:
  void buildMenus();
  // The second sensor's file `pair` of the walk `path` joins it in Review; the status bar says how it went.
  void joinSecondSensor(const QString& path, const PairedRecording& pair);
  void chooseRecording();
  void chooseExport();
  void chooseMappedCsv();
  bool writeAndOpen(const Recording& recording, QString name, QString* error);
  void choosePatientExport();
  void choosePatientImport();
  void chooseLanguage();
  void showAbout();
  void showAuditLog();

  QListWidget* m_steps = nullptr;
  QStackedWidget* m_pages = nullptr;
  ReviewPage* m_review = nullptr;
  ReportPage* m_report = nullptr;
  RecordingPage* m_recording = nullptr;
  PatientPage* m_patients = nullptr;
  CalibrationPage* m_calibration = nullptr;
  std::unique_ptr<Workspace> m_workspace;  // the clinic's, opened (and recovered) at start-up
};

}  // namespace passo
