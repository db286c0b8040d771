#include "patient_page.h"

#include <QComboBox>
#include <QDate>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "estimation/recording.h"
#include "report_labels.h"

namespace passo {

namespace {

QDoubleSpinBox* lengthBox(double max) {
  auto* box = new QDoubleSpinBox;
  box->setRange(0, max);
  box->setDecimals(2);
  box->setSingleStep(0.01);
  box->setSuffix(QStringLiteral(" m"));
  box->setSpecialValueText(QStringLiteral("—"));
  return box;
}

}  // namespace

QStringList PatientPage::protocols() {
  return {QStringLiteral("10 m walk"),       QStringLiteral("2-minute walk"), QStringLiteral("6-minute walk"),
          QStringLiteral("Timed Up and Go"), QStringLiteral("free walk"),     QStringLiteral("treadmill")};
}

PatientPage::PatientPage(QWidget* parent) : QWidget(parent) {
  m_search = new QLineEdit;
  m_search->setPlaceholderText(tr("Search by id or name"));
  m_search->setClearButtonEnabled(true);
  connect(m_search, &QLineEdit::textChanged, this, &PatientPage::search);
  m_list = new QListWidget;
  connect(m_list, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0 && row < static_cast<int>(m_listed.size())) setForm(m_listed[static_cast<std::size_t>(row)]);
  });
  auto* newPatient = new QPushButton(tr("New patient"));
  connect(newPatient, &QPushButton::clicked, this, &PatientPage::editNewPatient);
  auto* left = new QVBoxLayout;
  left->addWidget(m_search);
  left->addWidget(m_list, 1);
  left->addWidget(newPatient);

  m_pseudonym = new QLineEdit;
  m_pseudonym->setPlaceholderText(tr("e.g. P-0042 (no names needed)"));
  m_name = new QLineEdit;
  m_birthYear = new QSpinBox;
  m_birthYear->setRange(1900, QDate::currentDate().year());
  m_birthYear->setSpecialValueText(tr("not given"));
  m_birthYear->setMinimum(1899);
  m_birthYear->setValue(1899);
  m_sex = new QComboBox;
  m_sex->addItem(tr("not recorded"), QString());
  m_sex->addItem(tr("female"), QStringLiteral("female"));
  m_sex->addItem(tr("male"), QStringLiteral("male"));
  m_sex->addItem(tr("other"), QStringLiteral("other"));
  m_height = lengthBox(2.5);
  m_leg = lengthBox(1.5);
  m_foot = lengthBox(0.4);
  m_notes = new QPlainTextEdit;
  m_notes->setMaximumHeight(80);
  auto* form = new QFormLayout;
  form->addRow(tr("Patient id"), m_pseudonym);
  form->addRow(tr("Name (optional)"), m_name);
  form->addRow(tr("Birth year"), m_birthYear);
  form->addRow(tr("Sex"), m_sex);
  form->addRow(tr("Height"), m_height);
  form->addRow(tr("Leg length"), m_leg);
  form->addRow(tr("Foot length"), m_foot);
  form->addRow(tr("Notes"), m_notes);
  auto* saveButton = new QPushButton(tr("Save patient"));
  connect(saveButton, &QPushButton::clicked, this, [this] {
    QString error;
    emit message(save(&error) ? tr("Patient saved") : error);
  });
  auto* patientBox = new QGroupBox(tr("Patient"));
  auto* patientLayout = new QVBoxLayout(patientBox);
  patientLayout->addLayout(form);
  patientLayout->addWidget(saveButton, 0, Qt::AlignRight);

  m_protocol = new QComboBox;
  for (const QString& p : protocols()) m_protocol->addItem(ReportLabels::protocol(p.toStdString()), p);
  connect(m_protocol, &QComboBox::currentIndexChanged, this, &PatientPage::showInstructions);
  m_placement = new QComboBox;
  m_placement->setObjectName(QStringLiteral("placement"));
  m_secondPlacement = new QComboBox;
  m_secondPlacement->setObjectName(QStringLiteral("secondPlacement"));
  m_secondPlacement->addItem(tr("none"), QString());
  for (QComboBox* box : {m_placement, m_secondPlacement}) {
    for (const std::string& p : knownPlacements()) box->addItem(ReportLabels::placement(p), QString::fromStdString(p));
  }
  m_secondPlacement->setToolTip(
      tr("A second sensor recorded at the same time: the other foot, or the thigh of the "
         "shank's leg (double-segment stride length)"));
  m_instructions = new QLabel;
  m_instructions->setWordWrap(true);
  auto* start = new QPushButton(tr("Start the session"));
  QFont big = start->font();
  big.setPointSizeF(big.pointSizeF() * 1.3);
  start->setFont(big);
  start->setMinimumHeight(44);
  connect(start, &QPushButton::clicked, this, [this] {
    QString error;
    if (!startSession(m_protocol->currentData().toString(), m_placement->currentData().toString(), &error,
                      m_secondPlacement->currentData().toString())) {
      emit message(error);
    }
  });
  auto* sessionForm = new QFormLayout;
  sessionForm->addRow(tr("Test protocol"), m_protocol);
  sessionForm->addRow(tr("Sensor placement"), m_placement);
  sessionForm->addRow(tr("Second sensor"), m_secondPlacement);
  auto* sessionBox = new QGroupBox(tr("New session"));
  auto* sessionLayout = new QVBoxLayout(sessionBox);
  sessionLayout->addLayout(sessionForm);
  sessionLayout->addWidget(m_instructions);
  sessionLayout->addWidget(start);

  auto* right = new QVBoxLayout;
  right->addWidget(patientBox);
  right->addWidget(sessionBox);
  right->addStretch();
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(left, 1);
  layout->addLayout(right, 2);
  showInstructions();
}

void PatientPage::showInstructions() {
  const QString p = m_protocol->currentData().toString();
  QString text;
  if (p == QStringLiteral("10 m walk")) {
    text = tr("Mark 14 m on the floor; the patient walks at their usual speed; the middle 10 m count.");
  } else if (p == QStringLiteral("2-minute walk")) {
    text = tr("Two minutes of walking as far as possible, turning at the cones.");
  } else if (p == QStringLiteral("6-minute walk")) {
    text = tr("Six minutes back and forth along a 30 m corridor; rests are allowed, the clock runs on.");
  } else if (p == QStringLiteral("Timed Up and Go")) {
    text = tr("From a chair: stand up, walk 3 m, turn, walk back, sit down.");
  } else if (p == QStringLiteral("treadmill")) {
    text = tr("Set the belt speed and incline; record once the walking is steady.");
  } else {
    text = tr("Walk at the usual speed along a straight path, with turns if needed.");
  }
  m_instructions->setText(text + QStringLiteral(" ") +
                          tr("Strap the sensor on the instep, x forward if the strap allows (any orientation works)."));
}

void PatientPage::setWorkspace(Workspace* workspace) {
  m_workspace = workspace;
  search(m_search->text());
}

void PatientPage::search(const QString& text) {
  m_list->clear();
  m_listed.clear();
  if (!m_workspace) return;
  auto patients = m_workspace->findPatients(text.toStdString());
  if (!patients) {
    emit message(QString::fromStdString(patients.error().describe()));
    return;
  }
  m_listed = *patients;
  for (const Patient& p : m_listed) {
    const QString name = QString::fromStdString(p.name);
    m_list->addItem(name.isEmpty() ? QString::fromStdString(p.pseudonym)
                                   : QStringLiteral("%1 — %2").arg(QString::fromStdString(p.pseudonym), name));
  }
}

int PatientPage::listedPatients() const {
  return m_list->count();
}

void PatientPage::editNewPatient() {
  setForm(Patient{});
  m_current.reset();
  m_pseudonym->setFocus();
}

void PatientPage::setForm(const Patient& p) {
  m_current = p.id ? std::optional<Patient>(p) : std::nullopt;
  m_pseudonym->setText(QString::fromStdString(p.pseudonym));
  m_name->setText(QString::fromStdString(p.name));
  m_birthYear->setValue(p.birthYear.value_or(m_birthYear->minimum()));
  m_sex->setCurrentIndex(std::max(0, m_sex->findData(QString::fromStdString(p.sex))));
  m_height->setValue(p.height_m.value_or(0));
  m_leg->setValue(p.legLength_m.value_or(0));
  m_foot->setValue(p.footLength_m.value_or(0));
  m_notes->setPlainText(QString::fromStdString(p.notes));
}

Patient PatientPage::formPatient() const {
  Patient p = m_current.value_or(Patient{});
  p.pseudonym = m_pseudonym->text().trimmed().toStdString();
  p.name = m_name->text().trimmed().toStdString();
  p.birthYear = m_birthYear->value() > m_birthYear->minimum() ? std::optional<int>(m_birthYear->value()) : std::nullopt;
  p.sex = m_sex->currentData().toString().toStdString();
  auto length = [](const QDoubleSpinBox* box) {
    return box->value() > 0 ? std::optional<double>(box->value()) : std::nullopt;
  };
  p.height_m = length(m_height);
  p.legLength_m = length(m_leg);
  p.footLength_m = length(m_foot);
  p.notes = m_notes->toPlainText().toStdString();
  return p;
}

bool PatientPage::save(QString* error) {
  if (!m_workspace) {
    *error = tr("No workspace is open.");
    return false;
  }
  Patient p = formPatient();
  if (p.pseudonym.empty()) {
    *error = tr("Give the patient an id (a pseudonym such as P-0042).");
    return false;
  }
  if (p.id) {
    if (auto ok = m_workspace->updatePatient(p); !ok) {
      *error = QString::fromStdString(ok.error().describe());
      return false;
    }
  } else {
    auto id = m_workspace->addPatient(p);
    if (!id) {
      *error = tr("The patient could not be saved: %1").arg(QString::fromStdString(id.error().describe()));
      return false;
    }
    p.id = *id;
  }
  m_current = p;
  search(m_search->text());
  return true;
}

bool PatientPage::startSession(const QString& protocol, const QString& placement, QString* error,
                               const QString& secondPlacement) {
  if (!secondPlacement.isEmpty() && secondPlacement == placement) {
    *error = tr("The second sensor is on %1 too: choose another segment for it").arg(placement);
    return false;
  }
  if (!m_current && !save(error)) return false;
  if (m_current && formPatient().pseudonym != m_current->pseudonym && !save(error)) return false;
  SessionRecord s;
  s.patientId = m_current->id;
  s.date = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
  s.protocol = protocol.toStdString();
  s.placement = placement.toStdString();
  auto id = m_workspace->addSession(s);
  if (!id) {
    *error = QString::fromStdString(id.error().describe());
    return false;
  }
  emit sessionStarted(*m_current, *id, protocol, placement, secondPlacement);
  return true;
}

}  // namespace passo
