#include "review_page.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>

#include <numbers>

#include "estimation/foot_trajectory.h"
#include "io/recording_csv.h"
#include "path_view.h"
#include "signal_chart.h"

namespace passo {

ReviewPage::ReviewPage(QWidget* parent) : QWidget(parent) {
  m_summary = new QLabel(tr("No recording open. Use File > Open recording, or start Passo with --demo."));
  m_summary->setWordWrap(true);
  m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_gyroChart = new SignalChart;
  m_accChart = new SignalChart;
  m_pathView = new PathView;
  m_pathView->setMinimumSize(320, 240);

  auto* topButton = new QPushButton(tr("Top view"));
  auto* sideButton = new QPushButton(tr("Side view"));
  connect(topButton, &QPushButton::clicked, m_pathView, &PathView::viewFromTop);
  connect(sideButton, &QPushButton::clicked, m_pathView, &PathView::viewFromSide);
  auto* cameraBar = new QHBoxLayout;
  cameraBar->addWidget(new QLabel(tr("3D path (colour: speed)")));
  cameraBar->addStretch();
  cameraBar->addWidget(topButton);
  cameraBar->addWidget(sideButton);
  auto* pathPanel = new QWidget;
  auto* pathLayout = new QVBoxLayout(pathPanel);
  pathLayout->setContentsMargins(0, 0, 0, 0);
  pathLayout->addLayout(cameraBar);
  pathLayout->addWidget(m_pathView, 1);

  auto* charts = new QSplitter(Qt::Vertical);
  charts->addWidget(m_gyroChart);
  charts->addWidget(m_accChart);
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(charts);
  split->addWidget(pathPanel);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);
  split->setSizes({700, 600});

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(m_summary);
  layout->addWidget(split, 1);
}

QString ReviewPage::summaryText() const {
  return m_summary->text();
}

bool ReviewPage::openRecording(const QString& path, QString* error) {
  auto raw = readRecordingCsv(path.toStdString());
  if (!raw) {
    *error = QString::fromStdString(raw.error().describe());
    return false;
  }
  auto si = toSi(*raw);
  if (!si) {
    *error = QFileInfo(path).fileName() + ": " + QString::fromStdString(si.error().describe());
    return false;
  }
  auto path3d = trackFoot(*si);
  if (!path3d) {
    *error = QFileInfo(path).fileName() + ": " + QString::fromStdString(path3d.error().describe());
    return false;
  }

  // People read degrees (interfaces.md): the plot shows deg/s.
  std::vector<Eigen::Vector3d> gyrDeg(si->gyr.size());
  for (std::size_t i = 0; i < gyrDeg.size(); ++i) gyrDeg[i] = si->gyr[i] * (180.0 / std::numbers::pi);
  m_gyroChart->setSignal(path3d->time_s, gyrDeg, tr("Angular rate"), tr("deg/s"));
  m_accChart->setSignal(path3d->time_s, si->acc, tr("Specific force"), tr("m/s²"));

  std::vector<double> speed(path3d->velocity_mps.size());
  for (std::size_t i = 0; i < speed.size(); ++i) speed[i] = path3d->velocity_mps[i].norm();
  std::vector<Eigen::Vector3d> flats;
  for (std::size_t k = 0; k < path3d->stationary.size(); ++k) {
    if (path3d->stationary[k] && (k == 0 || !path3d->stationary[k - 1])) flats.push_back(path3d->position_m[k]);
  }
  m_pathView->setPath(path3d->position_m, speed, flats);

  const TimingReport timing = analyzeTiming(si->time_s);
  const Eigen::Vector3d end = path3d->position_m.back();
  m_summary->setText(tr("<b>%1</b> — %2 samples at %3 Hz, %4 s; %5 foot-flat periods; path %6 m; "
                        "end point %7 m from the start; %8 repeated timestamps, %9 gaps")
                         .arg(QFileInfo(path).fileName())
                         .arg(si->size())
                         .arg(si->sampleRateHz(), 0, 'f', 1)
                         .arg(si->durationS(), 0, 'f', 1)
                         .arg(path3d->stanceCount())
                         .arg(path3d->pathLengthM(), 0, 'f', 2)
                         .arg(end.norm(), 0, 'f', 2)
                         .arg(timing.repeatedTimestamps)
                         .arg(timing.gaps.size()));
  emit recordingOpened(path);
  return true;
}

}  // namespace passo
