#pragma once

#include <QImage>
#include <QList>
#include <QString>
#include <QWidget>
#include <functional>

#include <optional>

#include "estimation/analysis_corrections.h"
#include "estimation/body_measures.h"
#include "estimation/foot_analysis.h"
#include "estimation/gait_symmetry.h"
#include "estimation/protocol_outcome.h"
#include "estimation/recording.h"
#include "estimation/segment_analysis.h"
#include "report_pdf.h"
#include "report_segment_pdf.h"

class QLabel;
class QSortFilterProxyModel;
class QTabWidget;
class QToolButton;
class QUndoStack;

namespace passo {

class GaitCycleChart;
class GaitPhaseChart;
class TimeScrollBar;
class PathView;
class ReviewSession;
class SegmentStrideTableModel;
class SignalChart;
class StrideTableModel;
class StrideTableView;
class StrideTrendChart;
class VisitsView;
class Workspace;

// Review: the analysis of a recording (the core's analyzeFoot), shown as gait-phase, gait-cycle and
// per-stride plots, the stride table and the 3D foot path; one selected stride is highlighted in all of
// them. Corrections (a moved event, an excluded stride) are undoable and update every view; exports
// write the PDF report, the CSV files and a BIDS motion dataset.
class ReviewPage : public QWidget {
  Q_OBJECT

 public:
  explicit ReviewPage(QWidget* parent = nullptr);

  // Reads, converts and analyses a recording; on failure returns false and sets `error` to one line. The
  // recording's own placement (its `# placement:`) decides its analysis; the session's, for a file without.
  bool openRecording(const QString& path, QString* error);
  // The session's patient, protocol and placement, for the report and for recordings without a placement.
  void setReportContext(const ReportContext& context) {
    m_context = context;
    m_sessionPlacement = context.placement;
  }
  [[nodiscard]] const ReportContext& reportContext() const { return m_context; }
  void setWorkspace(Workspace* workspace);
  // The patient whose recordings are reviewed: their measures and stored stride-length models feed the
  // shank, thigh and lower-back analyses (workspace id 0: none stored).
  void setPatient(std::int64_t patientId, const BodyMeasures& body);
  // The analysis of a shank, thigh or lower-back recording, when that is what is open.
  [[nodiscard]] const std::optional<SegmentAnalysis>& segmentAnalysis() const { return m_segment; }
  // The patient's visits from the workspace, in the Visits tab; false with `error` when unreadable.
  bool showVisits(Workspace& workspace, std::int64_t patientId, QString* error);
  // The recording a session just made (the Recording page's): its analysis, as the clinician leaves it
  // (corrections included), is stored in the workspace as the session's, and the Visits tab shows it.
  void setSessionRecording(const QString& path, std::int64_t sessionId);
  // The workspace's session whose recording is open, or 0 (a file opened by hand is no session's).
  [[nodiscard]] std::int64_t openSessionId() const;
  [[nodiscard]] Workspace* workspace() const { return m_workspace; }
  [[nodiscard]] VisitsView* visitsView() const { return m_visits; }

  void selectStride(std::optional<std::size_t> stride);
  [[nodiscard]] std::optional<std::size_t> selectedStride() const { return m_selected; }
  // Moves the selected stride's event by `dt_s` (an undoable correction); false when refused.
  bool nudgeSelectedEvent(GaitEvent event, double dt_s, QString* error = nullptr);
  void toggleSelectedExcluded();

  // This segment recording is a walk of `distance_m` (a 10 m walk test): fit the patient's stride-length
  // constant, store it in the workspace and show the walk with it; false with `error` when it cannot.
  bool fitPersonalConstant(double distance_m, QString* error);
  // This segment recording and `otherWalks` (the same sensor at other paces), walks of `distances_m` (this
  // one's first): the patient's L = a V + b (the seed's walking-speed calibration), stored and applied at once.
  bool fitSpeedRegression(const QStringList& otherWalks, const std::vector<double>& distances_m, QString* error);
  // The same leg's thigh recording beside the open shank recording (one time base): the strides' length
  // from the thigh and shank double-segment model (Aminian et al. 2002); false with `error` when refused.
  bool addThighRecording(const QString& path, QString* error);
  // The other foot's recording of the same walk (a second sensor): analysed as the open one is, its
  // left-right symmetry shown in the summary (gait_symmetry.h).
  bool addOtherFoot(const QString& path, QString* error);
  [[nodiscard]] const std::vector<SymmetryItem>& symmetry() const { return m_symmetry; }
  // Both feet added: every view shows the other foot's recording instead, this one becomes the compared
  // foot; each keeps the clinician's corrections. False with `error` when there is no other foot.
  bool showOtherFoot(QString* error);

  // The clinician's name and interpretation, printed in every report from now on (the Report page's).
  void setReportNotes(const QString& clinician, const QString& interpretation) {
    m_clinician = clinician;
    m_interpretation = interpretation;
  }
  // Whether there is an analysis to report: a foot's, or a shank's, thigh's or lower back's.
  [[nodiscard]] bool hasReport() const;
  // Asks where, then writes (the Report (PDF) and CSV buttons, the Report page's).
  void chooseAndExportPdf();
  void chooseAndExportCsv();
  bool exportPdf(const QString& path, QString* error);
  // The report as it is now, to be written later and on any thread: it holds its own copies (the notes, the
  // 3D view grabbed now, the analysis shared). Returns an empty string once written, else why not. The
  // writers paint on a QPdfWriter with fontconfig's fonts and QImages only, which Qt allows on any thread
  // ("Painting in threads"); no widget, no pixmap.
  using ReportWriter = std::function<QString(const QString& path)>;
  [[nodiscard]] ReportWriter reportWriter();
  bool exportCsv(const QString& stridesPath, QString* error);  // and the summary beside it (_summary.csv)
  bool exportBids(const QString& folder, const QString& subject, const QString& task, QString* error);

  [[nodiscard]] ReviewSession* session() const { return m_session; }
  [[nodiscard]] QUndoStack* undoStack() const;
  [[nodiscard]] StrideTableModel* strideModel() const { return m_model; }
  [[nodiscard]] StrideTableView* strideTable() const { return m_table; }
  [[nodiscard]] SegmentStrideTableModel* segmentStrideModel() const { return m_segmentModel; }
  [[nodiscard]] GaitPhaseChart* phaseChart() const { return m_phase; }
  [[nodiscard]] TimeScrollBar* phaseScrollBar() const { return m_phaseScroll; }
  [[nodiscard]] SignalChart* gyroChart() const { return m_gyroChart; }
  [[nodiscard]] SignalChart* accChart() const { return m_accChart; }
  [[nodiscard]] PathView* pathView() const { return m_pathView; }
  [[nodiscard]] QString summaryText() const;
  [[nodiscard]] QTabWidget* tabs() const { return m_tabs; }
  [[nodiscard]] QToolButton* reportButton() const { return m_reportButton; }
  [[nodiscard]] QToolButton* csvButton() const { return m_csvButton; }
  [[nodiscard]] QToolButton* otherFootButton() const { return m_otherFootButton; }
  [[nodiscard]] QToolButton* switchFootButton() const { return m_switchFootButton; }
  [[nodiscard]] double lastOpenSeconds() const { return m_lastOpenS; }
  // The 3D view as the clinician left Review (grabbed as the page hides): the PDF's path when the report is
  // written from elsewhere (the Report step). Empty without OpenGL or a path.
  [[nodiscard]] const QImage& pathViewAsLeft() const { return m_pathViewAsLeft; }

 signals:
  void recordingOpened(const QString& path);
  void message(const QString& text);

 protected:
  void hideEvent(QHideEvent* event) override;

 private:
  QWidget* buildToolbar();
  QWidget* buildPathPanel();
  void showPathTitle();
  void refresh();
  Result<FootAnalysis> analyzeWithProgress(const Recording& si);
  // openRecording, with `placement` for a file that does not name its own.
  bool openRecordingAs(const QString& path, const QString& placement, QString* error);
  // False (with the reason in `error` and the summary) when the placement's analysis refuses the recording.
  bool showSegmentAnalysis(const Recording& si, const std::string& placement, QString* error = nullptr);
  void updateSummary();
  void storeSessionAnalysis();
  [[nodiscard]] QString protocolResultLine(const WalkProgress& walk) const;
  [[nodiscard]] QString symmetryLine() const;
  // The patient's visits for the report, when the recording shown is this session's (one of them).
  void addVisits(ReportContext& context) const;
  void chooseAndExportBids();
  void chooseAndFitPersonalConstant();
  void chooseAndFitSpeedRegression();
  Result<Recording> calibrated(const Recording& raw, QString* used = nullptr) const;
  Result<Recording> readCalibrated(const QString& path) const;
  bool personalModelCanBeStored(const QString& noPatient, QString* error) const;
  void markEventsInSignals(const QString& contactName, const std::vector<double>& contacts_s, const QString& liftName,
                           const std::vector<double>& lifts_s);
  void chooseAndAddThighRecording();
  void chooseAndAddOtherFoot();
  // The other foot's buttons: adding one to a foot, showing it once added.
  void updateFootButtons();
  // The other foot's recording `path` beside the open foot, with the clinician's `corrections` to it.
  bool compareWithOtherFoot(const QString& path, const AnalysisCorrections& corrections, QString* error);
  void showViewsForFoot(bool foot);
  void placeFlagsAfterStrideNumber();
  // The analysis refused the recording: the reason where the results would be, the raw signals in view,
  // and nothing offered that needs strides.
  void showNoAnalysis(const std::string& reason);
  void zoomSignalsTo(double start_s, double end_s);
  void showSegmentStride(std::size_t stride);

  ReviewSession* m_session = nullptr;
  StrideTableModel* m_model = nullptr;
  SegmentStrideTableModel* m_segmentModel = nullptr;  // the table's rows for a shank, thigh or lower back
  QSortFilterProxyModel* m_proxy = nullptr;
  StrideTableView* m_table = nullptr;
  QLabel* m_summary = nullptr;
  QTabWidget* m_tabs = nullptr;
  GaitPhaseChart* m_phase = nullptr;
  TimeScrollBar* m_phaseScroll = nullptr;  // under the gait-phase plot
  GaitCycleChart* m_pitchCycle = nullptr;
  GaitCycleChart* m_rateCycle = nullptr;
  StrideTrendChart* m_trend = nullptr;
  SignalChart* m_gyroChart = nullptr;
  SignalChart* m_accChart = nullptr;
  PathView* m_pathView = nullptr;
  QLabel* m_pathTitle = nullptr;
  QImage m_pathViewAsLeft;
  VisitsView* m_visits = nullptr;
  QString m_signalText;
  std::optional<std::size_t> m_selected;
  std::optional<SegmentAnalysis> m_segment;
  std::string m_segmentLengthModel;  // the lower back's model of the stored constant ("" the default)
  QToolButton* m_fitButton = nullptr;
  QToolButton* m_thighButton = nullptr;
  QToolButton* m_otherFootButton = nullptr;   // add the other foot's recording
  QToolButton* m_switchFootButton = nullptr;  // show the other foot's strides
  QToolButton* m_speedButton = nullptr;
  QToolButton* m_reportButton = nullptr;
  QToolButton* m_csvButton = nullptr;
  QWidget* m_results = nullptr;             // the path above the stride table
  bool m_signalsForced = false;             // the Signals tab was brought forward by a refused analysis
  std::optional<Recording> m_thigh;         // the shank's thigh, for the double-segment model
  QList<QToolButton*> m_correctionButtons;  // the foot's: exclude, move an event
  QWidget* m_pathPanel = nullptr;
  QWidget* m_cycles = nullptr;  // the foot's mean gait cycle plots
  std::int64_t m_patientId = 0;
  QString m_sessionRecording;  // setSessionRecording's: the file whose analyses are its session's
  std::int64_t m_sessionId = 0;
  Workspace* m_workspace = nullptr;
  std::vector<Visit> m_visitList;  // the patient's, as the Visits tab shows them
  BodyMeasures m_body;
  std::optional<Recording> m_recording;  // SI units, for the BIDS export
  // The other foot's recording of the walk, when added: its summary, and its strides with its first
  // sample on this recording's clock (from this one's first sample) when the two are on one time base, for
  // step time and double support.
  struct OtherFoot {
    GaitSummary summary;
    std::vector<StrideResult> strides;
    std::optional<double> offset_s;
  };
  std::optional<OtherFoot> m_otherFoot;
  AnalysisCorrections m_otherFootCorrections;  // the clinician's, made while the other foot was shown
  std::vector<SymmetryItem> m_symmetry;        // left / right, kept up to date with this foot's corrections
  ReportContext m_context;
  QString m_clinician, m_interpretation;  // setReportNotes's
  QString m_sessionPlacement;             // setReportContext's: a recording without a placement of its own has this one
  double m_lastOpenS = 0;
};

}  // namespace passo
