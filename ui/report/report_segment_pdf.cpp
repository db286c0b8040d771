#include "report_segment_pdf.h"

#include <algorithm>

#include "core_text.h"
#include "estimation/report_values.h"
#include "event_colours.h"
#include "report_labels.h"
#include "report_painter.h"
#include "report_plot.h"

namespace passo {

namespace {

constexpr double kPlotMm = 62;
constexpr double kTableHeaderMm = 3 * ReportPainter::kRowMm * 0.8;
constexpr double kFirstTableTopMm = ReportPainter::kMarginMm + 8 + 2 * (kPlotMm + 4) + 8 + kTableHeaderMm;
constexpr double kTableTopMm = ReportPainter::kMarginMm + kTableHeaderMm;
constexpr double kTableBottomMm = ReportPainter::kPageHeightMm - ReportPainter::kMarginMm - 3;
constexpr double kSignalWindowS = 8;  // a few strides: contacts stay readable
constexpr double kFlagsMm = 24;
constexpr double kSideMm = 12;

const QColor& kLeft = event_colours::kLeftContact;
const QColor& kRight = event_colours::kRightContact;
const QColor& kFinal = event_colours::kToeOff;

class SegmentReportWriter : public ReportPainter {
  Q_DECLARE_TR_FUNCTIONS(SegmentReportWriter)

 public:
  SegmentReportWriter(QPdfWriter& pdf, const SegmentAnalysis& a, const ReportContext& c)
      : ReportPainter(pdf, c), m_a(a), m_columns(segmentColumnsWithValues(a.strides)) {}

  bool write() {
    m_firstRows = static_cast<int>((kTableBottomMm - kFirstTableTopMm) / kRowMm);
    m_rowsPerPage = static_cast<int>((kTableBottomMm - kTableTopMm) / kRowMm);
    const auto rows = static_cast<int>(m_a.strides.size());
    m_pages = 2 + (rows > m_firstRows ? (rows - m_firstRows + m_rowsPerPage - 1) / m_rowsPerPage : 0) +
              (hasVisitsPage() ? 1 : 0);
    if (!m_p.begin(&m_pdf)) return false;
    summaryPage();
    newPage();
    eventsAndTablePages();
    if (hasVisitsPage()) {
      newPage();
      visitsPage();
    }
    footer();  // the last page's (newPage() draws the others')
    m_p.end();
    return true;
  }

 private:
  void summaryPage() {
    double y = titleAndHeader(tr("Body-worn inertial sensor: gait events from the segment's signal, stride length "
                                 "from a model"),
                              m_a.samples, m_a.sampleRateHz, m_a.duration_s);
    heading(y, tr("Summary"));
    y += 8;
    summaryTable(y, segmentSummaryItems(m_a.summary, m_c.demographics),
                 tr("Strides in the summary: those with no flag. Variability (CV) only from %1 strides. Cadence in "
                    "steps (both feet) per minute.")
                     .arg(kMinStridesForVariability));
    if (!m_c.symmetry.empty()) {  // the lower back's steps by the side that lands (gait_symmetry.h)
      y += 2;
      symmetryTable(y, m_c.symmetry,
                    tr("Each step from one initial contact to the next, the side of the foot that lands (the side the "
                       "weight goes to); the steps of the strides in the summary."));
    }
    y += 4;
    lastSectionOfTheFirstPage(y, tr("Strides, method and warnings"), [this](double& at) { methodAndWarnings(at); });
  }

  void methodAndWarnings(double& y) {
    std::size_t low = 0, turns = 0;
    for (const SegmentStride& s : m_a.strides) {
      low += s.flags.lowQuality;
      turns += s.flags.turn;
    }
    QString leftOut = tr("%1 of low quality: an implausible time or length").arg(low);
    if (m_a.turnsFlagged) {
      leftOut = tr("%1 turning: the heading changed by more than %2 deg; ").arg(turns).arg(kTurnDeg) + leftOut;
    }
    y += paragraph(kMarginMm, y, kTextWidthMm,
                   tr("%1 strides found, %2 in the summary (%3). %4 initial contacts in %5 walking bouts.")
                       .arg(m_a.summary.stridesFound)
                       .arg(m_a.summary.strides)
                       .arg(leftOut)
                       .arg(m_a.initialContacts_s.size())
                       .arg(m_a.bouts.size()));
    y += paragraph(kMarginMm, y, kTextWidthMm, tr("Gait events: %1.").arg(CoreText::of(m_a.eventMethod)));
    if (const QString trunk = ReportLabels::trunkTurns(m_a.turns); !trunk.isEmpty()) {
      y += paragraph(kMarginMm, y, kTextWidthMm,
                     tr("Turns of the trunk (yaw rate; El-Gohary et al. 2014): %1.").arg(trunk));
    }
    y += paragraph(kMarginMm, y, kTextWidthMm,
                   m_a.lengthModel.empty()
                       ? tr("Stride length: not estimated (the model needs the patient's leg length or height).")
                       : tr("Stride length: %1.").arg(CoreText::of(m_a.lengthModel)));
    warnings(y, m_a.warnings);
  }

  // The longest bout's middle stretch: the signal the events came from, with each contact marked.
  Plot signalPlot() const {
    Plot plot;
    plot.title = tr("Gait events: %1").arg(CoreText::of(m_a.signalName));
    plot.xLabel = tr("Time (s)");
    if (m_a.bouts.empty() || m_a.signal.empty() || m_a.signalTime_s.size() != m_a.signal.size()) return plot;
    const WalkingBout longest = *std::max_element(m_a.bouts.begin(), m_a.bouts.end(), [](const auto& a, const auto& b) {
      return a.end_s - a.start_s < b.end_s - b.start_s;
    });
    const double middle = (longest.start_s + longest.end_s) / 2;
    const double from = std::max(longest.start_s - 0.5, middle - kSignalWindowS / 2);
    const double to = std::min(longest.end_s + 0.5, middle + kSignalWindowS / 2);
    PlotLine line{{}, {}, ink(), {}};
    for (std::size_t i = 0; i < m_a.signal.size(); ++i) {
      const double t = m_a.signalTime_s[i];
      if (t >= from && t <= to) {
        line.x.push_back(t);
        line.y.push_back(m_a.signal[i]);
      }
    }
    plot.lines.push_back(line);
    for (std::size_t k = 0; k < m_a.initialContacts_s.size(); ++k) {
      const double t = m_a.initialContacts_s[k];
      if (t < from || t > to) continue;
      const Side side = k < m_a.initialContactSides.size() ? m_a.initialContactSides[k] : Side::Unknown;
      plot.markers.push_back(
          {t, (QStringLiteral("IC ") + ReportLabels::sideLetter(side)).trimmed(), side == Side::Left ? kLeft : kRight});
    }
    for (double t : m_a.finalContacts_s) {
      if (t >= from && t <= to) plot.markers.push_back({t, QStringLiteral("FC"), kFinal});
    }
    return plot;
  }

  Plot perStridePlot() const {
    Plot plot;
    const bool lengths = m_a.summary.strideLength_m.n > 0;
    plot.title = lengths ? tr("Stride time and length over the walk (strides in the summary)")
                         : tr("Stride time over the walk (strides in the summary)");
    plot.xLabel = tr("Time (s)");
    plot.yLabel = lengths ? tr("s, m") : tr("s");
    PlotLine time{{}, {}, kFinal, ReportLabels::withUnit("duration_s", "s"), true};
    PlotLine length{{}, {}, accent(), ReportLabels::withUnit("length_m", "m"), true};
    for (const SegmentStride& s : m_a.strides) {
      if (s.flags.any()) continue;
      time.x.push_back(s.end_s);
      time.y.push_back(s.duration_s);
      if (s.length_m) {
        length.x.push_back(s.end_s);
        length.y.push_back(*s.length_m);
      }
    }
    plot.lines.push_back(time);
    if (lengths) plot.lines.push_back(length);
    return plot;
  }

  [[nodiscard]] double columnWidth() const {
    return (kTextWidthMm - kFlagsMm - kSideMm) / static_cast<double>(std::max<std::size_t>(1, m_columns.size()));
  }

  void tableHeader(double& y) {
    const auto& columns = m_columns;
    const double w = columnWidth();
    for (std::size_t c = 0; c < columns.size(); ++c) {
      // Bottom-aligned like the side and flags headings; a gap of 3 mm keeps wrapped neighbours apart.
      columnHeading(kMarginMm + static_cast<double>(c) * w + 3, y, w - 3.8, kTableHeaderMm - 0.6,
                    ReportLabels::segmentColumn(columns[c]->key, columns[c]->unit), 6, Qt::AlignBottom);
    }
    const double sideX = kMarginMm + static_cast<double>(columns.size()) * w + 2;
    text(sideX, y + kTableHeaderMm - kRowMm, kSideMm, ReportLabels::parameter("side"), 6, true);
    text(kPageWidthMm - kMarginMm - kFlagsMm, y + kTableHeaderMm - kRowMm, kFlagsMm, tr("Flags"), 6, true);
    y += kTableHeaderMm;
    rule(y);
  }

  void row(double y, const SegmentStride& s, bool shaded) {
    const auto& columns = m_columns;
    const double w = columnWidth();
    if (shaded) shade(y);
    const QColor colour = s.flags.any() ? QColor(Qt::darkGray) : ink();
    for (std::size_t c = 0; c < columns.size(); ++c) {
      text(kMarginMm + static_cast<double>(c) * w, y, w,
           QString::fromStdString(formatValue(columns[c]->value(s), columns[c]->decimals)), 7, false, Qt::AlignRight,
           colour);
    }
    const double sideX = kMarginMm + static_cast<double>(columns.size()) * w + 2;
    text(sideX, y, kSideMm, ReportLabels::sideLetter(s.side), 7, false, Qt::AlignLeft, colour);
    text(kPageWidthMm - kMarginMm - kFlagsMm, y, kFlagsMm, ReportLabels::flags(s.flags), 6.5, false, Qt::AlignLeft,
         colour);
  }

  void eventsAndTablePages() {
    double y = kMarginMm;
    heading(y, tr("Gait events and strides"));
    y += 8;
    paintPlot(m_p, box(kMarginMm, y, kTextWidthMm, kPlotMm), signalPlot(), m_mm);
    y += kPlotMm + 4;
    paintPlot(m_p, box(kMarginMm, y, kTextWidthMm, kPlotMm), perStridePlot(), m_mm);
    y += kPlotMm + 4;
    heading(y, tr("Stride table"));
    y += 8;
    tableHeader(y);
    int onPage = 0;
    int capacity = m_firstRows;
    for (std::size_t k = 0; k < m_a.strides.size(); ++k) {
      if (onPage == capacity) {
        newPage();
        y = kMarginMm;
        tableHeader(y);
        onPage = 0;
        capacity = m_rowsPerPage;
      }
      row(y, m_a.strides[k], k % 2 == 1);
      y += kRowMm;
      ++onPage;
    }
    if (m_a.strides.empty()) text(kMarginMm, y, kTextWidthMm, tr("No strides."), 8.5);
  }

  const SegmentAnalysis& m_a;
  std::vector<const SegmentStrideColumn*> m_columns;
  int m_firstRows = 0;
  int m_rowsPerPage = 0;
};

}  // namespace

Result<void> writeSegmentReportPdf(const QString& path, const SegmentAnalysis& analysis, const ReportContext& context) {
  ReportContext withResult = context;
  withResult.protocolResult = ReportLabels::protocolResult(context.protocol.toStdString(), progressOf(analysis));
  return writePdfAtomically(path, QStringLiteral("Passo gait report %1").arg(context.patientId), [&](QPdfWriter& pdf) {
    SegmentReportWriter writer(pdf, analysis, withResult);
    return writer.write();
  });
}

}  // namespace passo
