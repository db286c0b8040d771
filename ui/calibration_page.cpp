#include "calibration_page.h"

#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "calibration_wizard.h"

namespace passo {

CalibrationPage::CalibrationPage(std::function<DeviceStream::Source()> source, QWidget* parent)
    : QWidget(parent), m_source(std::move(source)) {
  auto* text = new QLabel(
      tr("<h2>Calibration</h2><p>Calibrate the sensor in the room before the walk (Sabatini: body-fixed sensors need "
         "frequent calibration): the sensor on each of its six faces and six of its edges on the table (the turns "
         "between them calibrate the gyroscope as well as the accelerometer), a gyroscope rest, a magnetometer "
         "rotation away from metal. It takes about three minutes; the wizard guides each step.</p>"));
  text->setWordWrap(true);
  auto* start = new QPushButton(tr("Start the calibration wizard"));
  auto* skip = new QPushButton(tr("Skip: the device is factory-calibrated"));
  for (QPushButton* b : {start, skip}) b->setMinimumHeight(44);
  m_status = new QLabel;
  connect(start, &QPushButton::clicked, this, &CalibrationPage::runWizard);
  connect(skip, &QPushButton::clicked, this, [this] { emit done(false); });
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(text);
  layout->addWidget(start);
  layout->addWidget(skip);
  layout->addWidget(m_status);
  layout->addStretch();
}

void CalibrationPage::runWizard() {
  DeviceStream::Source source = m_source();
  source.speed = m_speed;
  // The name the recorder writes in the recording's `# device:` too, so Review finds it.
  auto* wizard = new CalibrationWizard(source, DeviceStream::unitOf(source), m_workspace, this);
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  connect(wizard, &QWizard::finished, this, [this, wizard](int) {
    m_status->setText(wizard->saved ? tr("Calibration saved for %1.").arg(wizard->device())
                                    : tr("No calibration saved."));
    emit done(wizard->saved);
  });
  wizard->open();
}

}  // namespace passo
