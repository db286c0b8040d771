#include "csv_mapping_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

#include "report_labels.h"

namespace passo {

namespace {

// Each channel's units, as the recording CSV accepts them.
const std::array<std::vector<Unit>, 3> kUnits{{{Unit::MetresPerSecond2, Unit::StandardGravity},
                                               {Unit::RadiansPerSecond, Unit::DegreesPerSecond},
                                               {Unit::Microtesla, Unit::Gauss, Unit::Milligauss}}};

// The time column's units and their seconds.
const std::array<std::pair<const char*, double>, 3> kTimeUnits{{{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}}};

QComboBox* columnChoice(const QStringList& columns, const QString& chosen, const QString& none) {
  auto* box = new QComboBox;
  box->addItem(none, QString());
  for (const QString& c : columns) box->addItem(c, c);
  box->setCurrentIndex(std::max(0, box->findData(chosen)));
  return box;
}

}  // namespace

CsvMappingDialog::CsvMappingDialog(const QStringList& columns, const CsvMapping& guess, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Import another CSV layout"));
  auto* form = new QFormLayout(this);
  auto* intro =
      new QLabel(tr("Which of the file's columns hold each sensor's x, y and z, and in which units. "
                    "The accelerometer reads specific force (+1 g up at rest)."));
  intro->setWordWrap(true);
  form->addRow(intro);
  const std::array<QString, 3> names{tr("Accelerometer x, y, z"), tr("Gyroscope x, y, z"), tr("Magnetometer x, y, z")};
  const std::array<std::array<std::string, 3>, 3> guessed{guess.acc, guess.gyr,
                                                          guess.mag.value_or(std::array<std::string, 3>{})};
  const std::array<Unit, 3> guessedUnits{guess.accUnit, guess.gyrUnit, guess.magUnit};
  for (int c = 0; c < 3; ++c) {
    auto* row = new QHBoxLayout;
    for (int a = 0; a < 3; ++a) {
      m_axes[c][a] = columnChoice(columns, QString::fromStdString(guessed[c][a]), c == 2 ? tr("none") : tr("choose"));
      connect(m_axes[c][a], &QComboBox::currentIndexChanged, this, &CsvMappingDialog::updateAcceptable);
      row->addWidget(m_axes[c][a], 1);
    }
    m_units[c] = new QComboBox;
    for (Unit u : kUnits[c]) m_units[c]->addItem(QString::fromUtf8(unitName(u)), static_cast<int>(u));
    m_units[c]->setCurrentIndex(std::max(0, m_units[c]->findData(static_cast<int>(guessedUnits[c]))));
    row->addWidget(m_units[c]);
    form->addRow(names[c], row);
  }
  auto* timing = new QHBoxLayout;
  m_time = columnChoice(columns, QString::fromStdString(guess.time), tr("none: rows at the sample rate"));
  m_timeUnit = new QComboBox;
  for (const auto& [name, seconds] : kTimeUnits) m_timeUnit->addItem(QString::fromLatin1(name), seconds);
  m_timeUnit->setCurrentIndex(std::max(0, m_timeUnit->findData(guess.timeToSeconds)));
  timing->addWidget(m_time, 1);
  timing->addWidget(m_timeUnit);
  form->addRow(tr("Time"), timing);
  m_rate = new QDoubleSpinBox;
  m_rate->setRange(1, 10000);
  m_rate->setDecimals(1);
  m_rate->setSuffix(tr(" Hz"));
  m_rate->setValue(guess.rateHz.value_or(100));
  form->addRow(tr("Sample rate"), m_rate);
  connect(m_time, &QComboBox::currentIndexChanged, this, &CsvMappingDialog::updateAcceptable);
  m_placement = new QComboBox;
  m_placement->addItem(tr("not known"), QString());
  for (const std::string& p : knownPlacements())
    m_placement->addItem(ReportLabels::placement(p), QString::fromStdString(p));
  form->addRow(tr("Sensor placement"), m_placement);
  m_missing = new QLabel;
  m_missing->setWordWrap(true);
  form->addRow(m_missing);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  m_ok = buttons->button(QDialogButtonBox::Ok);
  m_ok->setText(tr("Import"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
  updateAcceptable();
}

// OK once the accelerometer's and the gyroscope's three columns are chosen, and the magnetometer's all or
// none; the sample rate only matters without a time column.
void CsvMappingDialog::updateAcceptable() {
  auto chosen = [&](int c) {
    int n = 0;
    for (QComboBox* box : m_axes[c]) n += box->currentData().toString().isEmpty() ? 0 : 1;
    return n;
  };
  QString missing;
  if (chosen(0) < 3)
    missing = tr("Choose the accelerometer's x, y and z columns.");
  else if (chosen(1) < 3)
    missing = tr("Choose the gyroscope's x, y and z columns.");
  else if (chosen(2) != 0 && chosen(2) != 3)
    missing = tr("Choose all three magnetometer columns, or none.");
  m_missing->setText(missing);
  m_missing->setVisible(!missing.isEmpty());
  m_ok->setEnabled(missing.isEmpty());
  const bool timed = !m_time->currentData().toString().isEmpty();
  m_timeUnit->setEnabled(timed);
  m_rate->setEnabled(!timed);
}

CsvMapping CsvMappingDialog::mapping() const {
  CsvMapping m;
  auto columns = [&](int c) {
    std::array<std::string, 3> out;
    for (int a = 0; a < 3; ++a) out[a] = m_axes[c][a]->currentData().toString().toStdString();
    return out;
  };
  m.acc = columns(0);
  m.gyr = columns(1);
  if (!columns(2)[0].empty()) m.mag = columns(2);
  m.accUnit = static_cast<Unit>(m_units[0]->currentData().toInt());
  m.gyrUnit = static_cast<Unit>(m_units[1]->currentData().toInt());
  m.magUnit = static_cast<Unit>(m_units[2]->currentData().toInt());
  m.time = m_time->currentData().toString().toStdString();
  m.timeToSeconds = m_timeUnit->currentData().toDouble();
  if (m.time.empty()) m.rateHz = m_rate->value();
  return m;
}

QString CsvMappingDialog::placement() const {
  return m_placement->currentData().toString();
}

}  // namespace passo
