#pragma once

#include <QWidget>

#include <optional>

#include "io/workspace.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPlainTextEdit;
class QSpinBox;

namespace passo {

// Patient & session: a searchable list of the workspace's patients, the patient's form (pseudonymous
// id, optional name, birth year, sex, height, leg and foot lengths, notes), and a new session: test
// protocol, sensor placement, with the protocol's instructions. Starting the session stores it and hands
// over to calibration and recording.
class PatientPage : public QWidget {
  Q_OBJECT

 public:
  explicit PatientPage(QWidget* parent = nullptr);

  void setWorkspace(Workspace* workspace);
  void search(const QString& text);
  // Fills the form; save() adds the patient (no id yet) or updates it.
  void editNewPatient();
  void setForm(const Patient& patient);
  bool save(QString* error);
  // `secondPlacement`: a second sensor recorded at once (the other foot, the same leg's thigh); empty: none.
  bool startSession(const QString& protocol, const QString& placement, QString* error,
                    const QString& secondPlacement = {});

  [[nodiscard]] int listedPatients() const;
  [[nodiscard]] std::optional<Patient> currentPatient() const { return m_current; }
  [[nodiscard]] static QStringList protocols();

 signals:
  void sessionStarted(const passo::Patient& patient, qint64 sessionId, const QString& protocol,
                      const QString& placement, const QString& secondPlacement);
  void message(const QString& text);

 private:
  [[nodiscard]] Patient formPatient() const;
  void showInstructions();

  Workspace* m_workspace = nullptr;
  std::optional<Patient> m_current;
  std::vector<Patient> m_listed;
  QLineEdit* m_search = nullptr;
  QListWidget* m_list = nullptr;
  QLineEdit* m_pseudonym = nullptr;
  QLineEdit* m_name = nullptr;
  QSpinBox* m_birthYear = nullptr;
  QComboBox* m_sex = nullptr;
  QDoubleSpinBox* m_height = nullptr;
  QDoubleSpinBox* m_leg = nullptr;
  QDoubleSpinBox* m_foot = nullptr;
  QPlainTextEdit* m_notes = nullptr;
  QComboBox* m_protocol = nullptr;
  QComboBox* m_placement = nullptr;
  QComboBox* m_secondPlacement = nullptr;
  QLabel* m_instructions = nullptr;
};

}  // namespace passo
