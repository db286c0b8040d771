#include "review_page.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>

#include <numbers>

#include "estimation/foot_analysis.h"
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
  // People read degrees (interfaces.md): the plot shows deg/s.
  std::vector<double> time(si->size());
  for (std::size_t i = 0; i < time.size(); ++i) time[i] = si->time_s[i] - si->time_s.front();
  std::vector<Eigen::Vector3d> gyrDeg(si->gyr.size());
  for (std::size_t i = 0; i < gyrDeg.size(); ++i) gyrDeg[i] = si->gyr[i] * (180.0 / std::numbers::pi);
  m_gyroChart->setSignal(time, gyrDeg, tr("Angular rate"), tr("deg/s"));
  m_accChart->setSignal(time, si->acc, tr("Specific force"), tr("m/s²"));

  const QString name = QFileInfo(path).fileName();
  const TimingReport timing = analyzeTiming(si->time_s);
  const QString signalText = tr("<b>%1</b> — %2 samples at %3 Hz, %4 s; %5 repeated timestamps, %6 gaps")
                                 .arg(name)
                                 .arg(si->size())
                                 .arg(si->sampleRateHz(), 0, 'f', 1)
                                 .arg(si->durationS(), 0, 'f', 1)
                                 .arg(timing.repeatedTimestamps)
                                 .arg(timing.gaps.size());
  auto analysis = analyzeFoot(*si);
  if (!analysis) {
    // The signals are still worth seeing; the reason goes where the results would be.
    m_pathView->clearPath();
    m_summary->setText(signalText + "<br>" +
                       tr("No gait analysis: %1").arg(QString::fromStdString(analysis.error().message)));
    emit recordingOpened(path);
    return true;
  }
  const NavigationSolution& nav = analysis->navigation;
  std::vector<double> speed(nav.velocity_mps.size());
  for (std::size_t i = 0; i < speed.size(); ++i) speed[i] = nav.velocity_mps[i].norm();
  std::vector<Eigen::Vector3d> flats;
  for (const StanceEvents& e : analysis->events) flats.push_back(nav.position_m[e.stance.first]);
  m_pathView->setPath(nav.position_m, speed, flats);

  const GaitSummary& g = analysis->summary;
  m_summary->setText(signalText + "<br>" +
                     tr("%1 strides (%2 in the summary), %3 m; stride length %4 ± %5 m, stride time %6 ± %7 s, "
                        "speed %8 m/s; end point %9 m from the start")
                         .arg(g.stridesFound)
                         .arg(g.strides)
                         .arg(g.distance_m, 0, 'f', 2)
                         .arg(g.strideLength_m.mean, 0, 'f', 2)
                         .arg(g.strideLength_m.sd, 0, 'f', 2)
                         .arg(g.strideTime_s.mean, 0, 'f', 2)
                         .arg(g.strideTime_s.sd, 0, 'f', 2)
                         .arg(g.speed_mps.mean, 0, 'f', 2)
                         .arg(nav.position_m.back().norm(), 0, 'f', 2));
  emit recordingOpened(path);
  return true;
}

}  // namespace passo
