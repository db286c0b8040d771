#include "review_page.h"

#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTabWidget>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <future>
#include <numbers>
#include <numeric>

#include "core_text.h"
#include "estimation/calibration.h"
#include "estimation/gait_cycle.h"
#include "estimation/placement_analysis.h"
#include "estimation/report_values.h"
#include "estimation/segment_analysis.h"
#include "estimation/stride_models.h"
#include "estimation/version.h"
#include "event_colours.h"
#include "flow_layout.h"
#include "gait_cycle_chart.h"
#include "gait_phase_chart.h"
#include "io/analysis_json.h"
#include "io/bids_motion.h"
#include "io/device_clock.h"
#include "io/recording_csv.h"
#include "io/segment_analysis_json.h"
#include "io/stride_csv.h"
#include "io/summary_csv.h"
#include "io/text_file.h"
#include "io/visit_history.h"
#include "io/walk_outcome_json.h"
#include "io/workspace.h"
#include "path_view.h"
#include "report_labels.h"
#include "review_session.h"
#include "segment_stride_table_model.h"
#include "signal_chart.h"
#include "stride_table_model.h"
#include "stride_table_view.h"
#include "stride_trend_chart.h"
#include "time_scroll_bar.h"
#include "visits_view.h"

namespace passo {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kNudgeS = 0.01;         // one press moves an event by 10 ms
constexpr double kProgressAfterS = 300;  // recordings longer than this show a progress dialog
constexpr int kPhasesTab = 0;            // the tabs: phases, over the walk, signals, visits
constexpr int kSignalsTab = 2;
}  // namespace

ReviewPage::ReviewPage(QWidget* parent) : QWidget(parent) {
  m_session = new ReviewSession(this);
  m_summary = new QLabel(tr("No recording open. Use File > Open recording, or start Passo with --demo."));
  m_summary->setWordWrap(true);
  m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);

  m_phase = new GaitPhaseChart;
  m_pitchCycle = new GaitCycleChart;
  m_rateCycle = new GaitCycleChart;
  m_trend = new StrideTrendChart;
  m_gyroChart = new SignalChart;
  m_accChart = new SignalChart;
  auto* cycles = new QSplitter(Qt::Horizontal);
  cycles->addWidget(m_pitchCycle);
  cycles->addWidget(m_rateCycle);
  // Each time plot with a scroll bar under it, shown while part of the recording is out of view.
  auto* signalPanel = new QSplitter(Qt::Vertical);
  for (SignalChart* chart : {m_gyroChart, m_accChart}) {
    auto* bar = new TimeScrollBar(chart->timeAxis());
    connect(chart, &SignalChart::extentChanged, bar, &TimeScrollBar::setExtent);
    signalPanel->addWidget(withScrollBarBelow(chart, bar));
  }
  m_phaseScroll = new TimeScrollBar(m_phase->timeAxis());
  connect(m_phase, &GaitPhaseChart::extentChanged, m_phaseScroll, &TimeScrollBar::setExtent);
  auto* phases = new QSplitter(Qt::Vertical);
  phases->addWidget(withScrollBarBelow(m_phase, m_phaseScroll));
  phases->addWidget(cycles);
  m_cycles = cycles;
  m_tabs = new QTabWidget;
  m_tabs->addTab(phases, tr("Gait phases and cycle"));
  m_tabs->addTab(m_trend, tr("Over the walk"));
  m_tabs->addTab(signalPanel, tr("Signals"));
  m_visits = new VisitsView;
  m_tabs->addTab(m_visits, tr("Visits"));

  m_model = new StrideTableModel(m_session, this);
  m_segmentModel = new SegmentStrideTableModel(this);
  m_proxy = new QSortFilterProxyModel(this);
  m_proxy->setSourceModel(m_model);
  m_proxy->setSortRole(Qt::UserRole);
  m_table = new StrideTableView;
  m_table->setModel(m_proxy);
  m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
  connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& current) {
    if (!current.isValid()) return;
    const int row = m_proxy->mapToSource(current).row();
    if (m_proxy->sourceModel() == m_segmentModel) {
      showSegmentStride(static_cast<std::size_t>(row));
      return;
    }
    selectStride(static_cast<std::size_t>(row));
  });
  connect(m_proxy, &QAbstractItemModel::modelReset, this, &ReviewPage::placeFlagsAfterStrideNumber);
  connect(m_model, &StrideTableModel::correctionRefused, this,
          [this](const QString& why) { emit message(tr("Correction refused: %1").arg(why)); });

  auto* right = new QSplitter(Qt::Vertical);
  m_pathPanel = buildPathPanel();
  right->addWidget(m_pathPanel);
  right->addWidget(m_table);
  right->setSizes({450, 350});
  m_results = right;
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(m_tabs);
  split->addWidget(right);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(m_summary);
  layout->addWidget(buildToolbar());
  layout->addWidget(split, 1);
  connect(m_session, &ReviewSession::analysisChanged, this, &ReviewPage::refresh);
}

// The buttons in groups (undo, corrections, the models and the other foot, exports) that wrap onto a second
// row when the window is narrow or the language long (FlowLayout).
QWidget* ReviewPage::buildToolbar() {
  auto* bar = new QWidget;
  auto* flow = new FlowLayout(bar, 12);
  QHBoxLayout* row = nullptr;
  auto group = [&] {
    auto* box = new QWidget;
    row = new QHBoxLayout(box);
    row->setContentsMargins(0, 0, 0, 0);
    flow->addWidget(box);
  };
  group();
  auto button = [&](const QString& text, const QString& tip, auto slot, const QKeySequence& key = {}) {
    auto* b = new QToolButton;
    b->setText(text);
    b->setToolTip(key.isEmpty() ? tip : tip + QStringLiteral(" (%1)").arg(key.toString(QKeySequence::NativeText)));
    if (!key.isEmpty()) b->setShortcut(key);
    connect(b, &QToolButton::clicked, this, slot);
    row->addWidget(b);
    return b;
  };
  QUndoStack* undo = m_session->undoStack();
  QToolButton* undoButton = button(
      tr("Undo"), tr("Undo the last correction"), [undo] { undo->undo(); }, QKeySequence::Undo);
  QToolButton* redoButton = button(
      tr("Redo"), tr("Redo the correction"), [undo] { undo->redo(); }, QKeySequence::Redo);
  undoButton->setEnabled(false);
  redoButton->setEnabled(false);
  connect(undo, &QUndoStack::canUndoChanged, undoButton, &QWidget::setEnabled);
  connect(undo, &QUndoStack::canRedoChanged, redoButton, &QWidget::setEnabled);
  group();
  m_correctionButtons << button(
      tr("Exclude / include"), tr("Leave the selected stride out of the summary, or take it back"),
      [this] { toggleSelectedExcluded(); }, QKeySequence(Qt::Key_Delete));
  m_correctionButtons << button(
      tr("HS ◀"), tr("Heel strike of the selected stride 10 ms earlier"),
      [this] { nudgeSelectedEvent(GaitEvent::HeelStrike, -kNudgeS); }, QKeySequence(Qt::ALT | Qt::Key_Left));
  m_correctionButtons << button(
      tr("HS ▶"), tr("Heel strike of the selected stride 10 ms later"),
      [this] { nudgeSelectedEvent(GaitEvent::HeelStrike, kNudgeS); }, QKeySequence(Qt::ALT | Qt::Key_Right));
  m_correctionButtons << button(
      tr("TO ◀"), tr("Toe-off of the selected stride 10 ms earlier"),
      [this] { nudgeSelectedEvent(GaitEvent::ToeOff, -kNudgeS); }, QKeySequence(Qt::SHIFT | Qt::ALT | Qt::Key_Left));
  m_correctionButtons << button(
      tr("TO ▶"), tr("Toe-off of the selected stride 10 ms later"),
      [this] { nudgeSelectedEvent(GaitEvent::ToeOff, kNudgeS); }, QKeySequence(Qt::SHIFT | Qt::ALT | Qt::Key_Right));
  group();
  m_fitButton = button(tr("Personal K…"),
                       tr("This recording is a walk of known distance (a 10 m walk test): fit the patient's "
                          "stride-length constant for this sensor and store it with the patient"),
                       [this] { chooseAndFitPersonalConstant(); });
  m_fitButton->setEnabled(false);
  m_speedButton = button(tr("Speed calibration…"),
                         tr("This recording and two or more of the same sensor at other paces, each a walk of known "
                            "distance: fit the patient's stride length against walking speed (L = a V + b) and store "
                            "it with the patient"),
                         [this] { chooseAndFitSpeedRegression(); });
  m_speedButton->setEnabled(false);
  m_thighButton = button(tr("Thigh sensor…"),
                         tr("Add the same leg's thigh recording (one time base): stride length from the thigh "
                            "and shank double-segment model (Aminian et al. 2002)"),
                         [this] { chooseAndAddThighRecording(); });
  m_thighButton->setEnabled(false);
  m_otherFootButton = button(tr("Other foot…"),
                             tr("Add the other foot's recording of the same walk: left-right symmetry in the summary "
                                "and the report"),
                             [this] { chooseAndAddOtherFoot(); });
  m_switchFootButton = button(tr("Show the other foot"),
                              tr("Show the other foot's strides, plots and path; this foot's stay compared"), [this] {
                                QString error;
                                if (!showOtherFoot(&error)) emit message(error);
                              });
  m_otherFootButton->setEnabled(false);
  m_switchFootButton->setEnabled(false);
  group();
  m_reportButton = button(
      tr("Report (PDF)…"), tr("Export the gait report as PDF"), [this] { chooseAndExportPdf(); },
      QKeySequence(Qt::CTRL | Qt::Key_P));
  m_csvButton =
      button(tr("CSV…"), tr("Export the stride table and the summary as CSV"), [this] { chooseAndExportCsv(); });
  button(tr("BIDS…"), tr("Export the raw recording as a BIDS motion dataset"), [this] { chooseAndExportBids(); });
  return bar;
}

// The 3D view's title says the grid's spacing: 1 m squares, larger for a long walk's path.
void ReviewPage::showPathTitle() {
  m_pathTitle->setText(tr("3D path (colour: speed; grid %1 m)").arg(m_pathView->gridSpacingM()));
}

QWidget* ReviewPage::buildPathPanel() {
  m_pathView = new PathView;
  m_pathView->setMinimumSize(320, 240);
  auto* cameraBar = new QHBoxLayout;
  m_pathTitle = new QLabel;
  showPathTitle();
  cameraBar->addWidget(m_pathTitle);
  cameraBar->addStretch();
  auto add = [&](const QString& text, auto slot) {
    auto* b = new QPushButton(text);
    connect(b, &QPushButton::clicked, m_pathView, slot);
    cameraBar->addWidget(b);
  };
  add(tr("Top view"), &PathView::viewFromTop);
  add(tr("Side view"), &PathView::viewFromSide);
  add(tr("Follow"), &PathView::viewFollow);
  auto* shot = new QPushButton(tr("PNG…"));
  shot->setToolTip(tr("Save the 3D view as a PNG image"));
  connect(shot, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save the 3D view"), QString(), tr("PNG image (*.png)"));
    if (!path.isEmpty() && !m_pathView->grabFramebuffer().save(path)) emit message(tr("Could not save %1").arg(path));
  });
  cameraBar->addWidget(shot);
  auto* panel = new QWidget;
  auto* layout = new QVBoxLayout(panel);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(cameraBar);
  layout->addWidget(m_pathView, 1);
  return panel;
}

QString ReviewPage::summaryText() const {
  return m_summary->text();
}

QUndoStack* ReviewPage::undoStack() const {
  return m_session->undoStack();
}

void ReviewPage::setWorkspace(Workspace* workspace) {
  m_workspace = workspace;
  m_session->setWorkspace(workspace);
}

void ReviewPage::setPatient(std::int64_t patientId, const BodyMeasures& body) {
  m_patientId = patientId;
  m_body = body;
  QString error;
  if (m_workspace && patientId > 0 && !showVisits(*m_workspace, patientId, &error)) emit message(error);
}

void ReviewPage::setSessionRecording(const QString& path, std::int64_t sessionId) {
  m_sessionRecording = path;
  m_sessionId = sessionId;
}

std::int64_t ReviewPage::openSessionId() const {
  if (!m_workspace || m_sessionId <= 0 || m_sessionRecording.isEmpty() || m_context.recordingFile.isEmpty()) return 0;
  return QFileInfo(m_context.recordingFile) == QFileInfo(m_sessionRecording) ? m_sessionId : 0;
}

// The session's analysis into the workspace (its latest is the visit's), without the path (the recording's
// to recompute: an hour's is megabytes), then the visits again. Only for the recording the session made.
void ReviewPage::storeSessionAnalysis() {
  if (!m_workspace || m_sessionId <= 0 || m_sessionRecording.isEmpty()) return;
  const QString open = m_context.recordingFile;
  if (!(m_segment || m_session->hasAnalysis()) || QFileInfo(open) != QFileInfo(m_sessionRecording)) return;
  const std::string file = QFileInfo(open).fileName().toStdString();
  nlohmann::ordered_json json =
      m_segment ? segmentAnalysisJson(*m_segment, file) : analysisJson(m_session->analysis(), file);
  json.erase("trajectory");
  if (!m_symmetry.empty()) json["symmetry"] = symmetryJson(m_symmetry);
  QString error;
  if (auto stored = m_workspace->storeAnalysis(m_sessionId, std::nullopt, json.dump(), std::string(algorithmVersion()));
      !stored) {
    emit message(
        tr("The analysis was not stored in the workspace: %1").arg(QString::fromStdString(stored.error().describe())));
  } else if (m_patientId > 0 && !showVisits(*m_workspace, m_patientId, &error)) {
    emit message(error);
  }
}

// A shank, thigh or lower-back sensor: its own analysis (placement_analysis.h) with the patient's
// measures and stored constant, shown as a summary; the foot's views (stride table, cycle plots, path)
// stay empty and say so.
bool ReviewPage::showSegmentAnalysis(const Recording& si, const std::string& placement, QString* error) {
  m_session->clear();
  m_segment.reset();
  m_segmentModel->clear();
  showViewsForFoot(true);
  SegmentModelInputs inputs;
  inputs.body = m_body;
  inputs.thigh = m_thigh;
  m_segmentLengthModel.clear();
  QString model = tr("the model's general constant");
  if (m_workspace && m_patientId > 0) {
    auto stored = m_workspace->latestGaitModel(m_patientId, placement);
    // A constant belongs to its model: the shank's alone, or with its thigh (applyPersonalModel).
    if (stored && stored->has_value()) {
      const GaitModel& m = **stored;
      if (applyPersonalModel(placement, m.lengthModel, m.k, m.speedRegression, inputs)) {
        m_segmentLengthModel = inputs.lengthModel;
        const QString fitted = QString::fromStdString(m.fitted.substr(0, 10));
        model = m.speedRegression ? tr("the patient's speed regression (fitted %1)").arg(fitted)
                                  : tr("the patient's constant K = %1 (fitted %2)").arg(m.k, 0, 'f', 3).arg(fitted);
        if (!fittedByThisAlgorithm(m)) {
          const QString now =
              QString::fromUtf8(algorithmVersion().data(), static_cast<qsizetype>(algorithmVersion().size()));
          const auto fittedBy = fittingAlgorithm(m);
          model += fittedBy ? tr(" — fitted by algorithm %1, this is %2: fit it again")
                                  .arg(QString::fromStdString(*fittedBy), now)
                            : tr(" — fitted by an earlier algorithm (not recorded), this is %1: fit it again").arg(now);
        }
      }
    }
  }
  auto a = analyzeSegmentPlacement(si, placement, inputs);
  if (!a) {
    if (error) *error = CoreText::of(a.error().message);
    showNoAnalysis(a.error().message);
    return false;
  }
  const SegmentSummary& s = a->summary;
  QStringList parts;
  auto stat = [&](const std::string& key, const Statistic& v, int decimals, const QString& unit) {
    if (v.n == 0) return;
    parts << QStringLiteral("%1 <b>%2</b> ± %3 %4")
                 .arg(ReportLabels::parameter(key))
                 .arg(v.mean, 0, 'f', decimals)
                 .arg(v.sd, 0, 'f', decimals)
                 .arg(unit);
  };
  if (s.cadenceStepsPerMin) {
    parts << tr("%1 <b>%2</b> steps/min")
                 .arg(ReportLabels::parameter("cadence_strides_per_min"))
                 .arg(*s.cadenceStepsPerMin, 0, 'f', 1);
  }
  stat("stride_time_s", s.strideTime_s, 2, QStringLiteral("s"));
  stat("stride_length_m", s.strideLength_m, 2, QStringLiteral("m"));
  stat("speed_mps", s.speed_mps, 2, QStringLiteral("m/s"));
  stat("stance_pct", s.stancePct, 1, QStringLiteral("%"));
  QString text =
      m_signalText + "<br>" +
      tr("<b>%1</b>: %2 strides (%3 in the summary) in %n walking bout(s)", nullptr, static_cast<int>(a->bouts.size()))
          .arg(ReportLabels::placement(placement))
          .arg(s.stridesFound)
          .arg(s.strides) +
      "<br>" + parts.join(QStringLiteral(" · "));
  if (!a->lengthModel.empty()) {
    text += "<br>" + tr("Stride length: %1, with %2.").arg(CoreText::of(a->lengthModel), model);
  }
  if (const QString turns = ReportLabels::trunkTurns(a->turns); !turns.isEmpty()) {
    text += "<br>" + tr("Turns (El-Gohary et al. 2014): %1.").arg(turns);
  }
  m_symmetry = sidedStepSymmetry(*a);  // the lower back's steps by the side that lands; a leg's are one side's
  text += protocolResultLine(progressOf(*a)) + symmetryLine();
  for (const std::string& w : a->warnings) text += "<br>" + tr("Warning: %1").arg(CoreText::of(w));
  text += "<br><i>" +
          tr("Events from %1. The gait-cycle plots and 3D path are for foot sensors; the raw signals are in "
             "the Signals tab.")
              .arg(CoreText::of(a->eventMethod)) +
          "</i>";
  m_summary->setText(text);
  m_segment = std::move(*a);
  m_segmentModel->setStrides(m_segment->strides);
  m_phase->setSegmentAnalysis(*m_segment);
  markEventsInSignals(tr("initial contact"), m_segment->initialContacts_s, tr("final contact"),
                      m_segment->finalContacts_s);
  m_trend->setSegmentAnalysis(*m_segment);
  showViewsForFoot(false);
  m_tabs->setCurrentIndex(kPhasesTab);
  m_signalsForced = false;
  storeSessionAnalysis();
  return true;
}

// A foot's views (the path, the event corrections, its stride table) or a segment's (its stride table,
// the personal constant).
void ReviewPage::showViewsForFoot(bool foot) {
  m_proxy->setSourceModel(foot ? static_cast<QAbstractItemModel*>(m_model) : m_segmentModel);
  placeFlagsAfterStrideNumber();
  m_results->setVisible(true);
  m_pathPanel->setVisible(foot);
  m_cycles->setVisible(foot);
  for (QToolButton* b : m_correctionButtons) b->setEnabled(foot);
  // The personal models are a shank's, thigh's or lower back's, the thigh sensor a shank's: shown only where
  // they apply (as the other foot's buttons, updateFootButtons), so that the bar fits a narrow window.
  m_fitButton->setVisible(!foot);
  m_speedButton->setVisible(!foot);
  m_fitButton->setEnabled(!foot && m_workspace && m_patientId > 0);
  m_speedButton->setEnabled(!foot && m_workspace && m_patientId > 0);
  const bool shank = !foot && m_context.placement.startsWith(QStringLiteral("shank_"));
  m_thighButton->setVisible(shank);
  m_thighButton->setEnabled(shank);
  m_reportButton->setEnabled(true);
  m_csvButton->setEnabled(true);
  updateFootButtons();
}

namespace {
QString oppositeFoot(const QString& placement) {
  return QString::fromStdString(passo::oppositeFoot(placement.toStdString()));
}
}  // namespace

void ReviewPage::updateFootButtons() {
  const QString placement = m_context.placement;
  const bool foot = !m_segment && (placement.isEmpty() || placement.startsWith(QStringLiteral("foot_")));
  m_otherFootButton->setVisible(foot);
  m_switchFootButton->setVisible(foot);
  m_otherFootButton->setEnabled(foot && m_session->hasAnalysis());
  m_switchFootButton->setEnabled(foot && m_otherFoot.has_value());
  m_switchFootButton->setText(oppositeFoot(placement) == QStringLiteral("foot_left") ? tr("Show the left foot")
                                                                                     : tr("Show the right foot"));
}

// Why a row is grey is seen without scrolling: the flags (and the foot's "in summary" box) come right
// after the stride number on screen. The models keep their order (the CSV's and the copy's).
void ReviewPage::placeFlagsAfterStrideNumber() {
  QHeaderView* header = m_table->horizontalHeader();
  const bool foot = m_proxy->sourceModel() == m_model;
  std::vector<int> wanted{foot ? m_model->flagsColumn() : m_segmentModel->flagsColumn()};
  if (foot) wanted.push_back(m_model->inSummaryColumn());
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    const int logical = wanted[i], visual = 1 + static_cast<int>(i);
    if (logical < header->count() && header->visualIndex(logical) != visual) {
      header->moveSection(header->visualIndex(logical), visual);
    }
  }
}

void ReviewPage::showNoAnalysis(const std::string& reason) {
  m_summary->setText(m_signalText + "<br>" + tr("No gait analysis: %1").arg(CoreText::of(reason)));
  m_tabs->setCurrentIndex(kSignalsTab);  // what the recording holds, for the clinician to judge
  m_signalsForced = true;
  m_results->setVisible(false);  // the path and the stride table: nothing to show
  m_cycles->setVisible(false);
  for (QToolButton* b : m_correctionButtons) b->setEnabled(false);
  for (QToolButton* b : {m_fitButton, m_speedButton, m_thighButton, m_reportButton, m_csvButton}) {
    b->setEnabled(false);
  }
}

// The events on the raw signals too (a contact that looks wrong is checked against the signal it came from).
void ReviewPage::markEventsInSignals(const QString& contactName, const std::vector<double>& contacts_s,
                                     const QString& liftName, const std::vector<double>& lifts_s) {
  const std::vector<SignalChart::EventMarks> marks{{contactName, QColor(0x20, 0x24, 0x2a), contacts_s},
                                                   {liftName, event_colours::kToeOff, lifts_s}};
  m_gyroChart->setEvents(marks);
  m_accChart->setEvents(marks);
}

// A stride in the signals it came from: the stride with half a second either side (both times from the
// first sample, as the signals').
void ReviewPage::zoomSignalsTo(double start_s, double end_s) {
  m_gyroChart->zoomTo(start_s - 0.5, end_s + 0.5);
  m_accChart->zoomTo(start_s - 0.5, end_s + 0.5);
}

void ReviewPage::showSegmentStride(std::size_t stride) {
  if (!m_segment || stride >= m_segment->strides.size()) return;
  const SegmentStride& s = m_segment->strides[stride];
  zoomSignalsTo(s.start_s, s.end_s);
  m_phase->highlightStride(stride);
  m_trend->highlightStride(stride);
}

// A personal model is fitted on an open shank, thigh or lower-back recording and kept with a patient.
bool ReviewPage::personalModelCanBeStored(const QString& noPatient, QString* error) const {
  if (!m_segment || !m_recording) {
    *error = tr("open a shank, thigh or lower-back recording first (a foot sensor measures its strides)");
    return false;
  }
  if (!m_workspace || m_patientId <= 0) {
    *error = noPatient;
    return false;
  }
  return true;
}

// Another recording of the session's kind (a thigh, a walk at another pace), read as the open one is.
Result<Recording> ReviewPage::readCalibrated(const QString& path) const {
  auto raw = readRecordingCsv(path.toStdString());
  if (!raw) return tl::unexpected(raw.error());
  return calibrated(*raw);
}

// A walk of known distance (a 10 m walk test, say): the patient's constant of this sensor's model, K =
// distance / the lengths with K = 1 (stride_models.h), stored with the patient and applied at once.
bool ReviewPage::fitPersonalConstant(double distance_m, QString* error) {
  if (!personalModelCanBeStored(tr("choose the patient first: the constant is stored with them"), error)) return false;
  const std::string placement = m_context.placement.toStdString();
  SegmentModelInputs inputs;
  inputs.body = m_body;
  inputs.lengthModel = m_segmentLengthModel;  // the model the walk is shown with
  inputs.thigh = m_thigh;
  auto lengths = calibrationWalkLengths(*m_recording, placement, inputs);
  auto k = lengths ? fitModelConstant(*lengths, distance_m) : Result<double>(tl::unexpected(lengths.error()));
  if (!k) {
    *error = QString::fromStdString(k.error().message);
    return false;
  }
  GaitModel model;
  model.patientId = m_patientId;
  model.placement = placement;
  model.lengthModel = lengthModelName(placement, inputs);
  model.k = *k;
  model.distance_m = distance_m;
  model.source = m_context.recordingFile.toStdString();
  if (auto ok = m_workspace->storeGaitModel(model); !ok) {
    *error = QString::fromStdString(ok.error().describe());
    return false;
  }
  showSegmentAnalysis(*m_recording, placement);
  emit message(tr("K = %1 from %2 %3 over %4 m, stored with the patient")
                   .arg(*k, 0, 'f', 3)
                   .arg(lengths->size())
                   .arg(placement == "waist" ? tr("steps") : tr("strides"))
                   .arg(distance_m, 0, 'f', 1));
  return true;
}

// The seed's walking-speed calibration: this walk and the others of the same sensor at other paces, each
// its distance between its first and last initial contact, give the person's line L = a V + b
// (stride_models.h); stored with the patient, every later stride takes its length from its time through it.
bool ReviewPage::fitSpeedRegression(const QStringList& otherWalks, const std::vector<double>& distances_m,
                                    QString* error) {
  if (!personalModelCanBeStored(tr("choose the patient first: the regression is stored with them"), error)) {
    return false;
  }
  const std::string placement = m_context.placement.toStdString();
  SegmentModelInputs inputs;
  inputs.body = m_body;
  std::vector<Recording> walks{*m_recording};
  std::string sources = m_context.recordingFile.toStdString();
  for (const QString& path : otherWalks) {
    auto si = readCalibrated(path);
    if (!si) {
      *error = QString::fromStdString(si.error().describe());
      return false;
    }
    if (!si->placement.empty() && si->placement != placement) {
      *error = tr("%1 is a %2 recording, this one %3")
                   .arg(QFileInfo(path).fileName(), QString::fromStdString(si->placement), m_context.placement);
      return false;
    }
    walks.push_back(std::move(*si));
    sources += ", " + path.toStdString();
  }
  if (walks.size() < 3) {
    *error = tr("three or more walks at different paces (this one and two others)");
    return false;
  }
  if (distances_m.size() != walks.size()) {
    *error = tr("a distance for each walk");
    return false;
  }
  std::vector<double> speeds, lengths;
  for (std::size_t i = 0; i < walks.size(); ++i) {
    auto point = calibrationWalkPoint(walks[i], placement, inputs, distances_m[i]);
    if (!point) {
      *error = (i == 0 ? tr("this recording") : QFileInfo(otherWalks[static_cast<int>(i) - 1]).fileName()) + ": " +
               QString::fromStdString(point.error().message);
      return false;
    }
    speeds.push_back(point->speed_mps);
    lengths.push_back(point->strideLength_m);
  }
  auto line = passo::fitSpeedRegression(speeds, lengths);
  if (!line) {
    *error = QString::fromStdString(line.error().message);
    return false;
  }
  GaitModel model;
  model.patientId = m_patientId;
  model.placement = placement;
  model.lengthModel = "speed-regression";
  model.speedRegression = *line;
  model.distance_m = std::accumulate(distances_m.begin(), distances_m.end(), 0.0);
  model.source = sources;
  if (auto ok = m_workspace->storeGaitModel(model); !ok) {
    *error = QString::fromStdString(ok.error().describe());
    return false;
  }
  showSegmentAnalysis(*m_recording, placement);
  emit message(tr("L = %1 V + %2 m (r² %3) from %4 walks, stored with the patient")
                   .arg(line->slope, 0, 'f', 3)
                   .arg(line->intercept, 0, 'f', 3)
                   .arg(line->r2, 0, 'f', 3)
                   .arg(walks.size()));
  return true;
}

// The other walks by file, then each walk's distance (a 10 m walkway: the distance between the first and the
// last initial contact the sensor finds, a little under the walkway's length).
void ReviewPage::chooseAndFitSpeedRegression() {
  const QStringList others = QFileDialog::getOpenFileNames(this, tr("The same sensor's walks at other paces"),
                                                           QString(), tr("Recording (*.csv)"));
  if (others.isEmpty()) return;
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Speed calibration"));
  auto* form = new QFormLayout(&dialog);
  form->addRow(new QLabel(tr("Distance of each walk between its first and its last initial contact (m):")));
  std::vector<QDoubleSpinBox*> boxes;
  QStringList names{tr("This recording")};
  for (const QString& path : others) names << QFileInfo(path).fileName();
  for (const QString& name : names) {
    auto* box = new QDoubleSpinBox;
    box->setRange(1.0, 1000.0);
    box->setDecimals(2);
    box->setValue(10.0);
    form->addRow(name, box);
    boxes.push_back(box);
  }
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  form->addRow(buttons);
  if (dialog.exec() != QDialog::Accepted) return;
  std::vector<double> distances;
  for (const QDoubleSpinBox* box : boxes) distances.push_back(box->value());
  QString error;
  if (!fitSpeedRegression(others, distances, &error)) {
    QMessageBox::warning(this, tr("Speed calibration"), tr("No regression was stored: %1").arg(error));
  }
}

bool ReviewPage::addThighRecording(const QString& path, QString* error) {
  if (!m_segment || !m_recording || !m_context.placement.startsWith(QStringLiteral("shank_"))) {
    *error = tr("open the shank recording first: the thigh goes with the same leg's shank");
    return false;
  }
  auto si = readCalibrated(path);
  if (!si) {
    *error = QString::fromStdString(si.error().describe());
    return false;
  }
  // A second device's thigh: its samples on the shank's clock (each file's device_clock note).
  if (auto aligned = putOnTimeBaseOf(*si, *m_recording); !aligned) {
    *error = QFileInfo(path).fileName() + ": " + QString::fromStdString(aligned.error().message);
    return false;
  }
  std::optional<Recording> before = std::move(m_thigh);
  m_thigh = std::move(*si);
  if (!showSegmentAnalysis(*m_recording, m_context.placement.toStdString(), error)) {
    // Refused (not one time base, no leg measures): the shank alone again, and the reason.
    m_thigh = std::move(before);
    showSegmentAnalysis(*m_recording, m_context.placement.toStdString());
    return false;
  }
  emit message(tr("Thigh recording %1 added: double-segment stride length").arg(QFileInfo(path).fileName()));
  return true;
}

void ReviewPage::chooseAndAddThighRecording() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("The same leg's thigh recording"), QString(), tr("Recording (*.csv)"));
  if (path.isEmpty()) return;
  QString error;
  if (!addThighRecording(path, &error)) {
    QMessageBox::warning(this, tr("Thigh sensor"), tr("The thigh recording was not used: %1").arg(error));
  }
}

void ReviewPage::chooseAndFitPersonalConstant() {
  bool ok = false;
  const double distance = QInputDialog::getDouble(
      this, tr("Personal K"), tr("Distance walked between the first and the last heel strike of this recording (m):"),
      10.0, 1.0, 1000.0, 2, &ok);
  if (!ok) return;
  QString error;
  if (!fitPersonalConstant(distance, &error)) {
    QMessageBox::warning(this, tr("Personal K"), tr("No constant was stored: %1").arg(error));
  }
}

bool ReviewPage::showVisits(Workspace& workspace, std::int64_t patientId, QString* error) {
  auto visits = visitHistory(workspace, patientId);
  if (!visits) {
    *error = QString::fromStdString(visits.error().describe());
    return false;
  }
  m_visits->setVisits(*visits);
  m_visitList = std::move(*visits);
  return true;
}

void ReviewPage::addVisits(ReportContext& context) const {
  if (m_sessionId <= 0 || m_sessionRecording.isEmpty() ||
      QFileInfo(context.recordingFile) != QFileInfo(m_sessionRecording))
    return;
  for (std::size_t i = 0; i < m_visitList.size(); ++i) {
    if (m_visitList[i].session.id == m_sessionId) context.thisVisit = i;
  }
  if (context.thisVisit) context.visits = m_visitList;
}

// The analysis on a worker thread; for a long recording a progress dialog keeps the window alive and can
// cancel it (the filter stops within a few thousand samples).
Result<FootAnalysis> ReviewPage::analyzeWithProgress(const Recording& si) {
  std::atomic<bool> cancel{false};
  FootAnalysisSettings settings;
  settings.navigation.cancel = &cancel;
  auto future = std::async(std::launch::async, [&si, &settings] { return analyzeFoot(si, settings); });
  if (si.durationS() < kProgressAfterS || !isVisible()) return future.get();
  QProgressDialog progress(tr("Analysing %1 min of walking…").arg(si.durationS() / 60, 0, 'f', 0), tr("Cancel"), 0, 0,
                           this);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(300);
  while (future.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    if (progress.wasCanceled()) cancel = true;
  }
  return future.get();
}

// The recording in SI units through the latest calibration the workspace holds for its sensor unit (the
// recording's `# device:`, the name the calibration wizard stored it under) from before the recording
// started: the in-room calibration of the guided workflow applies to the walks recorded after it, and a
// later calibration does not change an earlier walk. The nominal gains without one.
Result<Recording> ReviewPage::calibrated(const Recording& raw, QString* used) const {
  const std::string device = recordingDevice(raw);
  if (m_workspace && !device.empty()) {
    auto calibration = m_workspace->latestCalibration(device, recordingStarted(raw));
    if (!calibration) return tl::unexpected(calibration.error());
    if (calibration->has_value()) {
      if (used) *used = ReportLabels::workspaceCalibration(device, (*calibration)->created);
      return applyCalibration(raw, **calibration);
    }
  }
  if (used) *used = tr("nominal gains of the recording");
  return toSi(raw);
}

bool ReviewPage::openRecording(const QString& path, QString* error) {
  return openRecordingAs(path, m_sessionPlacement, error);
}

bool ReviewPage::openRecordingAs(const QString& path, const QString& placementWithoutHeader, QString* error) {
  QElapsedTimer timer;
  timer.start();
  auto raw = readRecordingCsv(path.toStdString());
  if (!raw) {
    *error = QString::fromStdString(raw.error().describe());
    return false;
  }
  QString calibration;
  auto si = calibrated(*raw, &calibration);
  if (!si) {
    *error = QFileInfo(path).fileName() + ": " + QString::fromStdString(si.error().describe());
    return false;
  }
  // People read degrees (interfaces.md): the plot shows deg/s.
  std::vector<double> time(si->size());
  for (std::size_t i = 0; i < time.size(); ++i) time[i] = si->time_s[i] - si->time_s.front();
  std::vector<Eigen::Vector3d> gyrDeg(si->gyr.size());
  for (std::size_t i = 0; i < gyrDeg.size(); ++i) gyrDeg[i] = si->gyr[i] * kDeg;
  m_gyroChart->setSignal(time, gyrDeg, tr("Angular rate"), tr("deg/s"));
  m_accChart->setSignal(time, si->acc, tr("Specific force"), tr("m/s²"));

  // As the analyses see them: a hole of a few lost samples is integrated (bridged) across, a gap is not.
  const TimingReport timing = analyzeTiming(si->time_s);
  const std::size_t gaps = gapsLongerThan(timing, kMaxBridgedGapS);
  m_signalText = tr("<b>%1</b> — %2 samples at %3 Hz, %4 s; %5 repeated timestamps, %6 gaps, %7 short holes")
                     .arg(QFileInfo(path).fileName())
                     .arg(si->size())
                     .arg(si->sampleRateHz(), 0, 'f', 1)
                     .arg(si->durationS(), 0, 'f', 1)
                     .arg(timing.repeatedTimestamps)
                     .arg(gaps)
                     .arg(timing.gaps.size() - gaps) +
                 "; " + tr("calibration: %1").arg(calibration);
  m_context.recordingFile = path;
  // The file says where its sensor was (the recorder writes it); another session's placement must not
  // make a shank a foot.
  m_context.placement = si->placement.empty() ? placementWithoutHeader : QString::fromStdString(si->placement);
  m_context.calibration = calibration;
  m_segment.reset();
  m_thigh.reset();
  m_otherFoot.reset();
  m_pathViewAsLeft = QImage();  // another walk's path
  m_otherFootCorrections = {};
  m_context.otherFootRecording.clear();
  m_symmetry.clear();
  m_segmentModel->clear();
  showViewsForFoot(true);
  const std::string placement = m_context.placement.toStdString();
  if (!placement.empty() && !placement.starts_with("foot_")) {
    showSegmentAnalysis(*si, placement);
    m_recording = std::move(*si);
    m_selected.reset();
    m_lastOpenS = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
    emit recordingOpened(path);
    return true;
  }
  // The walk shown before goes first: an hour's recording and analysis hold some 300 MB, and the new
  // one's would be built beside them.
  m_recording.reset();
  m_session->clear();
  auto analysis = analyzeWithProgress(*si);
  m_recording = std::move(*si);
  m_selected.reset();
  if (!analysis) {
    showNoAnalysis(analysis.error().message);
    m_lastOpenS = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
    emit recordingOpened(path);
    return true;
  }
  // A new path, even of as many samples as the one shown (the other foot's, recorded at once): refresh()
  // redraws the path only when its length changes, as corrections never change the path.
  m_pathView->clearPath();
  m_session->setAnalysis(std::move(*analysis), path);
  if (m_tabs->currentIndex() == kSignalsTab && m_signalsForced) m_tabs->setCurrentIndex(kPhasesTab);
  m_signalsForced = false;
  m_lastOpenS = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
  emit recordingOpened(path);
  return true;
}

void ReviewPage::hideEvent(QHideEvent* event) {
  // The view the clinician turned the path to, for the report saved from the next step.
  if (m_pathView->isValid() && m_pathView->pathPointCount() > 0) m_pathViewAsLeft = m_pathView->grabFramebuffer();
  QWidget::hideEvent(event);
}

// Every view from the session's (corrected) analysis.
void ReviewPage::refresh() {
  updateFootButtons();
  if (!m_session->hasAnalysis()) {
    m_pathView->clearPath();
    m_phase->clear();
    return;
  }
  const FootAnalysis& a = m_session->analysis();
  const NavigationSolution& nav = a.navigation;
  if (m_pathView->sourcePointCount() != nav.position_m.size()) {
    std::vector<double> speed(nav.velocity_mps.size());
    for (std::size_t i = 0; i < speed.size(); ++i) speed[i] = nav.velocity_mps[i].norm();
    std::vector<Eigen::Vector3d> flats;
    for (const StanceEvents& e : a.events) flats.push_back(nav.position_m[e.stance.first]);
    m_pathView->setPath(nav.position_m, speed, flats);
    showPathTitle();
  }
  m_phase->setAnalysis(a);
  std::vector<double> heelStrikes, toeOffs;
  for (const StanceEvents& e : a.events) {
    if (e.heelStrike_s) heelStrikes.push_back(*e.heelStrike_s);
    if (e.toeOff_s) toeOffs.push_back(*e.toeOff_s);
  }
  markEventsInSignals(tr("heel strike"), heelStrikes, tr("toe-off"), toeOffs);
  m_pitchCycle->setCurve(gaitCycle(a, a.pitchAngle_rad), tr("Foot pitch"), tr("deg"), kDeg);
  m_rateCycle->setCurve(gaitCycle(a, a.pitchRate_radps), tr("Pitch rate"), tr("deg/s"), kDeg);
  m_trend->setAnalysis(a);
  if (m_selected && *m_selected < a.strides.size()) {
    selectStride(m_selected);
  } else {
    m_selected.reset();
  }
  updateSummary();
}

void ReviewPage::updateSummary() {
  const FootAnalysis& a = m_session->analysis();
  if (m_otherFoot) {  // this foot's summary follows the clinician's corrections: so does the comparison
    m_symmetry = twoFeetSymmetry(m_context.placement.toStdString(), a.summary, a.strides, m_otherFoot->summary,
                                 m_otherFoot->strides, m_otherFoot->offset_s);
  }
  // Both feet over the walk when their clocks agree; a walk's feet on two clocks would mislead side by side.
  if (m_otherFoot && m_otherFoot->offset_s) {
    const bool left = m_context.placement == QStringLiteral("foot_left");
    m_trend->setOtherFoot(m_otherFoot->strides, *m_otherFoot->offset_s,
                          left ? tr("right foot (triangles)") : tr("left foot (triangles)"));
  } else {
    m_trend->clearOtherFoot();
  }
  QStringList parts;
  for (const SummaryItem& item : summaryItems(a.summary, m_context.demographics)) {
    if (!item.value) continue;
    QString text =
        QStringLiteral("%1 <b>%2</b>")
            .arg(ReportLabels::parameter(item.key), QString::fromStdString(formatValue(item.value, item.decimals)));
    if (item.sd) text += QStringLiteral(" ± %1").arg(QString::fromStdString(formatValue(item.sd, item.decimals)));
    text += QStringLiteral(" %1").arg(ReportLabels::unit(item.unit));
    if (item.cvPct) text += tr(" (CV %1 %)").arg(*item.cvPct, 0, 'f', 1);
    parts << text;
  }
  // Paced walking: the metronome's cadence, as recorded, against the measured one (a beat is a step;
  // a stride is two steps).
  if (m_recording) {
    for (const auto& [key, value] : m_recording->metadata) {
      int paced = 0;
      if (std::sscanf(value.c_str(), "metronome: %d steps/min", &paced) == 1 && paced > 0 &&
          a.summary.cadenceStridesPerMin) {
        parts << tr("paced at <b>%1</b> steps/min (%2 strides/min), walked at %3")
                     .arg(paced)
                     .arg(paced / 2.0, 0, 'f', 1)
                     .arg(*a.summary.cadenceStridesPerMin, 0, 'f', 1);
        break;
      }
    }
  }
  const AnalysisCorrections& c = m_session->corrections();
  QString corrections;
  if (!c.empty()) {
    corrections = tr("; %1 events moved, %2 strides excluded by you").arg(c.moves.size()).arg(c.excludedStrides.size());
  }
  // With both feet, which one the strides, plots and path below are.
  QString foot;
  if (m_otherFoot) {
    foot = (m_context.placement == QStringLiteral("foot_left") ? tr("<b>Left foot</b>") : tr("<b>Right foot</b>")) +
           QStringLiteral(": ");
  }
  m_summary->setText(
      m_signalText + "<br>" + foot +
      tr("%1 strides (%2 in the summary)%3").arg(a.summary.stridesFound).arg(a.summary.strides).arg(corrections) +
      "<br>" + parts.join(QStringLiteral(" · ")) + protocolResultLine(progressOf(a)) + symmetryLine());
  storeSessionAnalysis();
}

bool ReviewPage::addOtherFoot(const QString& path, QString* error) {
  if (!compareWithOtherFoot(path, {}, error)) return false;
  if (timesSteps(m_symmetry)) {
    emit message(tr("The other foot's recording %1 added: left-right symmetry, step time and double support")
                     .arg(QFileInfo(path).fileName()));
  } else if (m_otherFoot->offset_s) {
    emit message(tr("The other foot's recording %1 added: left-right symmetry of the means (the feet do not keep "
                    "one rhythm: no step time or double support)")
                     .arg(QFileInfo(path).fileName()));
  } else {
    emit message(tr("The other foot's recording %1 added: left-right symmetry of the means (the two recordings "
                    "are not on one clock: no step time or double support)")
                     .arg(QFileInfo(path).fileName()));
  }
  return true;
}

bool ReviewPage::compareWithOtherFoot(const QString& path, const AnalysisCorrections& corrections, QString* error) {
  const QString open = m_context.placement;
  if (!m_session->hasAnalysis() || m_segment || !(open.isEmpty() || open.startsWith(QStringLiteral("foot_")))) {
    *error = tr("open one foot's recording first: the other foot's is compared with it");
    return false;
  }
  auto si = readCalibrated(path);
  if (!si) {
    *error = QString::fromStdString(si.error().describe());
    return false;
  }
  const QString placement = QString::fromStdString(si->placement);
  if (!placement.isEmpty() && placement != oppositeFoot(open)) {
    *error = tr("%1 is a %2 recording; the other foot's (%3) is needed")
                 .arg(QFileInfo(path).fileName(), placement, oppositeFoot(open));
    return false;
  }
  // A second device's foot: its samples on this foot's clock (each file's device_clock note), so that the
  // two feet's events can be compared; without a common clock only the summaries are.
  std::optional<double> offset;
  if (m_recording && !si->time_s.empty() && !m_recording->time_s.empty() && putOnTimeBaseOf(*si, *m_recording)) {
    offset = si->time_s.front() - m_recording->time_s.front();
  }
  auto other = analyzeWithProgress(*si);  // as the open foot's: an hour's analysis shows its progress
  if (other && !corrections.empty()) other = applyCorrections(*other, corrections);
  if (!other) {
    *error = QFileInfo(path).fileName() + ": " + QString::fromStdString(other.error().message);
    return false;
  }
  m_otherFoot = OtherFoot{other->summary, other->strides, offset};
  m_otherFootCorrections = corrections;
  m_context.otherFootRecording = path;
  updateSummary();
  updateFootButtons();
  return true;
}

// The two feet change places: the other foot's recording opens (with the corrections made to it before)
// and this one, as corrected now, is compared with it. This foot's summary is taken as it is: only the
// newly shown foot is analysed again.
bool ReviewPage::showOtherFoot(QString* error) {
  if (!m_otherFoot || !m_session->hasAnalysis()) {
    *error = tr("add the other foot's recording first");
    return false;
  }
  const QString from = m_session->recording();
  const QString fromPlacement = m_context.placement;
  const AnalysisCorrections fromCorrections = m_session->corrections();
  const OtherFoot shownBefore{m_session->analysis().summary, m_session->analysis().strides,
                              m_otherFoot->offset_s ? std::optional(-*m_otherFoot->offset_s) : std::nullopt};
  const QString to = m_context.otherFootRecording;
  const AnalysisCorrections toCorrections = m_otherFootCorrections;
  if (!openRecordingAs(to, oppositeFoot(fromPlacement), error)) return false;
  if (!m_session->hasAnalysis()) return true;  // refused now (its calibration changed): the reason is shown
  if (!toCorrections.empty()) m_session->restoreCorrections(toCorrections, error);
  m_otherFoot = shownBefore;
  m_otherFootCorrections = fromCorrections;
  m_context.otherFootRecording = from;
  updateSummary();
  updateFootButtons();
  emit message(tr("Showing %1; %2 is compared with it").arg(QFileInfo(to).fileName(), QFileInfo(from).fileName()));
  return true;
}

void ReviewPage::chooseAndAddOtherFoot() {
  const QString path = QFileDialog::getOpenFileName(this, tr("The other foot's recording of this walk"), QString(),
                                                    tr("Recording (*.csv)"));
  if (path.isEmpty()) return;
  QString error;
  if (!addOtherFoot(path, &error)) {
    QMessageBox::warning(this, tr("Other foot"), tr("The other foot's recording was not used: %1").arg(error));
  }
}

// Left / right means and their symmetry index (Robinson et al. 1987), as a line of the summary.
QString ReviewPage::symmetryLine() const {
  if (m_symmetry.empty()) return {};
  return "<br>" + tr("<b>Left / right</b>: %1").arg(ReportLabels::symmetry(m_symmetry).toHtmlEscaped());
}

// The session's test protocol and its own result (the 10 m walk's speed, the timed walks' distance), as a
// line of the summary; nothing for a protocol without one.
QString ReviewPage::protocolResultLine(const WalkProgress& walk) const {
  const QString result = ReportLabels::protocolResult(m_context.protocol.toStdString(), walk);
  if (result.isEmpty()) return {};
  return QStringLiteral("<br><b>%1</b>: %2")
      .arg(ReportLabels::protocol(m_context.protocol.toStdString()).toHtmlEscaped(), result.toHtmlEscaped());
}

void ReviewPage::selectStride(std::optional<std::size_t> stride) {
  if (!m_session->hasAnalysis()) return;
  const FootAnalysis& a = m_session->analysis();
  if (stride && *stride >= a.strides.size()) stride.reset();
  m_selected = stride;
  m_phase->highlightStride(stride);
  m_trend->highlightStride(stride);
  if (!stride) {
    m_pathView->highlight(std::nullopt);
    return;
  }
  const StrideResult& s = a.strides[*stride];
  const auto& t = a.navigation.time_s;
  m_pathView->highlight(std::make_pair(nearestSample(t, s.start_s), nearestSample(t, s.end_s)));
  zoomSignalsTo(s.start_s, s.end_s);
  // Keep the table's current row on this stride (the proxy may sort it anywhere).
  const QModelIndex row = m_proxy->mapFromSource(m_model->index(static_cast<int>(*stride), 0));
  if (m_table->currentIndex().row() != row.row()) {
    m_table->selectionModel()->setCurrentIndex(row, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  }
}

bool ReviewPage::nudgeSelectedEvent(GaitEvent event, double dt_s, QString* error) {
  if (!m_selected) {
    if (error) *error = tr("select a stride first");
    return false;
  }
  const StrideResult& s = m_session->analysis().strides[*m_selected];
  const std::optional<double> now = event == GaitEvent::HeelStrike ? s.heelStrike_s : s.toeOff_s;
  if (!now) {
    if (error) *error = tr("this stride has no such event");
    return false;
  }
  QString why;
  if (!m_session->moveEvent(*m_selected, event, *now + dt_s, &why)) {
    emit message(tr("Correction refused: %1").arg(why));
    if (error) *error = why;
    return false;
  }
  return true;
}

void ReviewPage::toggleSelectedExcluded() {
  if (!m_selected) return;
  m_session->setExcluded(*m_selected, !m_session->corrections().excludedStrides.contains(*m_selected));
}

bool ReviewPage::hasReport() const {
  return m_session->hasAnalysis() || m_segment.has_value();
}

bool ReviewPage::exportPdf(const QString& path, QString* error) {
  const QString why = reportWriter()(path);
  if (why.isEmpty()) return true;
  *error = why;
  return false;
}

ReviewPage::ReportWriter ReviewPage::reportWriter() {
  ReportContext notes = m_context;
  if (!m_clinician.isEmpty()) notes.clinician = m_clinician;
  notes.interpretation = m_interpretation;
  if (!m_session->hasAnalysis() && m_segment) {
    // A shank, thigh or lower-back sensor: its own report (no path, no foot phases).
    ReportContext context = notes;
    context.placement = QString::fromStdString(m_segment->placement);
    context.symmetry = m_symmetry;  // the lower back's steps by side
    addVisits(context);
    return [context, segment = *m_segment](const QString& path) {
      auto ok = writeSegmentReportPdf(path, segment, context);
      return ok ? QString() : QString::fromStdString(ok.error().describe());
    };
  }
  if (!m_session->hasAnalysis()) {
    return [why = tr("no analysis to report")](const QString&) { return why; };
  }
  ReportContext context = notes;
  context.symmetry = m_symmetry;
  addVisits(context);
  if (m_otherFoot && m_otherFoot->offset_s) {
    context.otherFootStrides = m_otherFoot->strides;
    context.otherFootOffset_s = m_otherFoot->offset_s;
  }
  // The 3D view as the clinician left it; without an OpenGL context the report draws a top view.
  context.path3d = m_pathView->isValid() && m_pathView->isVisible() ? m_pathView->grabFramebuffer() : m_pathViewAsLeft;
  return [context, analysis = m_session->sharedAnalysis()](const QString& path) {
    auto ok = writeReportPdf(path, *analysis, context);
    return ok ? QString() : QString::fromStdString(ok.error().describe());
  };
}

bool ReviewPage::exportCsv(const QString& stridesPath, QString* error) {
  const bool segment = !m_session->hasAnalysis() && m_segment;
  if (!m_session->hasAnalysis() && !segment) {
    *error = tr("no analysis to export");
    return false;
  }
  const std::string source = (segment ? m_context.recordingFile : m_session->recording()).toStdString();
  const nlohmann::ordered_json json =
      segment ? segmentAnalysisJson(*m_segment, source) : analysisJson(m_session->analysis(), source);
  const std::string strides = segment ? formatSegmentStrideCsv(*m_segment) : formatStrideCsv(m_session->analysis());
  const QFileInfo info(stridesPath);
  const QString summaryPath = info.dir().filePath(info.completeBaseName() + QStringLiteral("_summary.csv"));
  const std::string summary =
      summaryCsvHeader() + "\n" + summaryCsvCells(json.at("summary"), symmetryJson(m_symmetry)) + "\n";
  for (const auto& [file, text] : {std::pair{stridesPath, strides}, std::pair{summaryPath, summary}}) {
    if (auto ok = writeFileAtomically(file.toStdString(), text); !ok) {
      *error = QString::fromStdString(ok.error().describe());
      return false;
    }
  }
  return true;
}

bool ReviewPage::exportBids(const QString& folder, const QString& subject, const QString& task, QString* error) {
  if (!m_recording) {
    *error = tr("no recording open");
    return false;
  }
  BidsNames names;
  names.subject = subject.toStdString();
  names.task = task.toStdString();
  auto ok = writeBidsMotion(folder.toStdString(), names, *m_recording, m_session->recording().toStdString());
  if (!ok) {
    *error = QString::fromStdString(ok.error().describe());
    return false;
  }
  return true;
}

void ReviewPage::chooseAndExportPdf() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export the report"), QString(), tr("PDF (*.pdf)"));
  if (path.isEmpty()) return;
  QString error;
  if (!exportPdf(path, &error)) {
    QMessageBox::warning(this, tr("Report"), tr("The report could not be written: %1").arg(error));
  } else {
    emit message(tr("Report written to %1").arg(path));
  }
}

void ReviewPage::chooseAndExportCsv() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export the stride table"), QString(), tr("CSV (*.csv)"));
  if (path.isEmpty()) return;
  QString error;
  if (!exportCsv(path, &error)) {
    QMessageBox::warning(this, tr("CSV"), tr("The CSV files could not be written: %1").arg(error));
  } else {
    emit message(tr("Stride table and summary written beside %1").arg(path));
  }
}

void ReviewPage::chooseAndExportBids() {
  const QString folder = QFileDialog::getExistingDirectory(this, tr("BIDS dataset folder"));
  if (folder.isEmpty()) return;
  bool ok = false;
  const QString subject = QInputDialog::getText(this, tr("BIDS"), tr("Subject label (letters and digits):"),
                                                QLineEdit::Normal, m_context.patientId, &ok);
  if (!ok) return;
  QString error;
  if (!exportBids(folder, subject, QStringLiteral("walk"), &error)) {
    QMessageBox::warning(this, tr("BIDS"), tr("The BIDS files could not be written: %1").arg(error));
  } else {
    emit message(tr("BIDS motion files written to %1").arg(folder));
  }
}

}  // namespace passo
