#include "report_pdf.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QFileInfo>
#include <QPainter>
#include <QPdfWriter>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "estimation/gait_cycle.h"
#include "estimation/report_values.h"
#include "event_colours.h"
#include "report_labels.h"
#include "report_painter.h"
#include "report_plot.h"

namespace passo {

namespace {

constexpr double kPageWidthMm = ReportPainter::kPageWidthMm;
constexpr double kPageHeightMm = ReportPainter::kPageHeightMm;
constexpr double kMarginMm = ReportPainter::kMarginMm;
constexpr double kRowMm = ReportPainter::kRowMm;
constexpr double kTableHeaderMm = 3 * kRowMm * 0.8;
constexpr double kFirstTableTopMm = kMarginMm + 8 + 114 + 8 + kTableHeaderMm;  // below the foot path
constexpr double kTableTopMm = kMarginMm + kTableHeaderMm;
constexpr double kTableBottomMm = kPageHeightMm - kMarginMm - 3;
constexpr double kDeg = 180.0 / std::numbers::pi;

const QColor kInk(0x20, 0x24, 0x2a);
const QColor kAccent(0x1f, 0x5f, 0x99);
const QColor kStance(0x1f, 0x77, 0xb4, 40);

// The pages of the foot's report.
class ReportWriter : public ReportPainter {
  Q_DECLARE_TR_FUNCTIONS(ReportWriter)

 public:
  ReportWriter(QPdfWriter& pdf, const FootAnalysis& a, const ReportContext& c) : ReportPainter(pdf, c), m_a(a) {}

  void write() {
    m_rowsFirstTablePage = static_cast<int>((kTableBottomMm - kFirstTableTopMm) / kRowMm);
    m_rowsPerTablePage = static_cast<int>((kTableBottomMm - kTableTopMm) / kRowMm);
    m_pages = 3 + tablePagesAfterTheFirst() + (hasVisitsPage() ? 1 : 0);
    if (!m_p.begin(&m_pdf)) return;
    m_p.setFont(font(9));
    double y = 0;
    if (!summaryPage(y)) {
      newPage();
      y = kMarginMm;
    }
    plotsPage(y);
    newPage();
    pathAndTablePages();
    if (hasVisitsPage()) {
      newPage();
      visitsPage();
    }
    footer();  // the last page's (newPage() draws the others')
    m_p.end();
  }

  [[nodiscard]] bool ok() const { return m_pages > 0; }

  // The stride table's pages after page 3: the same layout as pathAndTablePages(), so that "Page i of N"
  // is right before anything is drawn.
  [[nodiscard]] int tablePagesAfterTheFirst() const {
    int pages = 0;
    int onPage = 0;
    int capacity = m_rowsFirstTablePage;
    for (std::size_t k = 0; k < m_a.strides.size(); ++k) {
      if (onPage == capacity) {
        ++pages;
        onPage = 0;
        capacity = m_rowsPerTablePage;
      }
      ++onPage;
    }
    return pages;
  }

 private:
  // Whether the plots follow the summary's last section on its page (page 2), from `plotsTop`.
  bool summaryPage(double& plotsTop) {
    double y = titleAndHeader(tr("Foot-mounted inertial sensor, zero-velocity-aided navigation"), m_a.samples,
                              m_a.sampleRateHz, m_a.duration_s);
    heading(y, tr("Summary"));
    y += 8;
    summaryTable(y, summaryItems(m_a.summary, m_c.demographics),
                 tr("Strides in the summary: those with no flag. Variability (CV) only from %1 strides. Cadence "
                    "in strides (one foot) per minute.")
                     .arg(kMinStridesForVariability));
    if (!m_c.symmetry.empty()) {
      y += 2;
      QString note = tr("The strides, plots and path of this report are the %1's.")
                         .arg(m_c.placement == QStringLiteral("foot_left") ? tr("left foot") : tr("right foot"));
      if (timesSteps(m_c.symmetry)) {
        note += QStringLiteral(" ") +
                tr("Step time: from the other foot's heel strike to this foot's. Double support: both feet on the "
                   "ground, from this foot's heel strike to the other's toe-off and from the other's heel strike "
                   "to this foot's toe-off, in % of this foot's gait cycle (Perry 1992); from both recordings on "
                   "one clock.");
      } else if (m_c.otherFootOffset_s) {
        note += QStringLiteral(" ") +
                tr("No step time or double support: on one clock the two feet do not keep one rhythm (their strides "
                   "do not alternate).");
      }
      symmetryTable(y, m_c.symmetry, note);
    }
    y += 4;
    const bool plotsFollow = lastSectionOfTheFirstPage(
        y, tr("Strides, flags and warnings"), [this](double& at) { flagsAndWarnings(at); }, kPlotsPageMm);
    plotsTop = y;
    return plotsFollow;
  }

  void flagsAndWarnings(double& y) {
    std::size_t partial = 0, turn = 0, saturated = 0, low = 0, excluded = 0, backward = 0;
    for (const StrideResult& s : m_a.strides) {
      partial += s.flags.partial;
      turn += s.flags.turn;
      saturated += s.flags.saturated;
      low += s.flags.lowQuality;
      excluded += s.flags.excluded;
      backward += s.flags.backward;
    }
    const double w = kPageWidthMm - 2 * kMarginMm;
    y += paragraph(kMarginMm, y, w,
                   tr("%1 strides found, %2 in the summary. Flagged: %3 partial (gait initiation or termination), "
                      "%4 turns, %5 saturated, %6 low quality, %7 excluded by the clinician.")
                       .arg(m_a.summary.stridesFound)
                       .arg(m_a.summary.strides)
                       .arg(partial)
                       .arg(turn)
                       .arg(saturated)
                       .arg(low)
                       .arg(excluded));
    if (backward > 0) y += paragraph(kMarginMm, y, w, tr("%1 steps back (walked backwards).").arg(backward));
    warnings(y, m_a.warnings);
  }

  // A few strides from the middle of the walk: pitch rate with the events, stance shaded.
  Plot gaitPhasePlot() const {
    Plot plot;
    plot.title = tr("Gait phases: foot pitch rate, stance shaded");
    plot.xLabel = tr("Time (s)");
    plot.yLabel = tr("deg/s");
    if (m_a.events.size() < 3) return plot;
    const std::size_t mid = m_a.events.size() / 2;
    const std::size_t first = mid > 1 ? mid - 1 : 0;
    const std::size_t last = std::min(m_a.events.size() - 1, first + 3);
    const auto& t = m_a.navigation.time_s;
    const std::size_t i0 = m_a.events[first].stance.first;
    const std::size_t i1 = m_a.events[last].stance.last;
    PlotLine line{{}, {}, kInk, {}};
    for (std::size_t i = i0; i <= i1 && i < t.size(); ++i) {
      line.x.push_back(t[i]);
      line.y.push_back(m_a.pitchRate_radps[i] * kDeg);
    }
    plot.lines.push_back(line);
    for (std::size_t k = first; k <= last; ++k) {
      const StanceEvents& e = m_a.events[k];
      const double from = e.heelStrike_s.value_or(t[e.stance.first]);
      const double to = e.toeOff_s.value_or(t[e.stance.last]);
      plot.spans.push_back({std::max(from, t[i0]), std::min(to, t[i1]), kStance});
      if (e.heelStrike_s) plot.markers.push_back({*e.heelStrike_s, QStringLiteral("HS"), event_colours::kHeelStrike});
      plot.markers.push_back({e.footFlat_s, QStringLiteral("FF"), event_colours::kFootFlat});
      plot.markers.push_back({e.heelOff_s, QStringLiteral("HO"), event_colours::kHeelOff});
      if (e.toeOff_s) plot.markers.push_back({*e.toeOff_s, QStringLiteral("TO"), event_colours::kToeOff});
    }
    return plot;
  }

  Plot cyclePlot(const std::vector<double>& signal, const QString& title, const QString& unit) const {
    const GaitCycleCurve c = gaitCycle(m_a, signal);
    Plot plot;
    plot.title = tr("%1, mean ± SD of %2 cycles").arg(title).arg(c.strides);
    plot.xLabel = tr("Gait cycle (%), heel strike to heel strike");
    plot.yLabel = unit;
    if (c.strides == 0) return plot;
    PlotBand band{c.percent, {}, {}, QColor(0x1f, 0x5f, 0x99, 60)};
    PlotLine mean{c.percent, {}, kAccent, {}};
    for (std::size_t j = 0; j < c.percent.size(); ++j) {
      band.low.push_back((c.mean[j] - c.sd[j]) * kDeg);
      band.high.push_back((c.mean[j] + c.sd[j]) * kDeg);
      mean.y.push_back(c.mean[j] * kDeg);
    }
    plot.bands.push_back(band);
    plot.lines.push_back(mean);
    plot.markers.push_back({c.toeOffPct, tr("toe-off"), event_colours::kToeOff});
    return plot;
  }

  Plot perStridePlot() const {
    Plot plot;
    const bool bothFeet = m_c.otherFootOffset_s && !m_c.otherFootStrides.empty();
    plot.title = bothFeet ? tr("Stride length and speed, both feet (the %1's as triangles)")
                                .arg(m_c.placement == QStringLiteral("foot_left") ? tr("right foot") : tr("left foot"))
                          : tr("Stride length and speed over the walk (strides in the summary)");
    plot.xLabel = tr("Time (s)");
    plot.yLabel = tr("m, m/s");
    const QColor speedColour(0xd3, 0x54, 0x00);
    auto foot = [&](const std::vector<StrideResult>& strides, double offset_s, bool triangles) {
      PlotLine length{{},   {},       kAccent, triangles ? QString() : ReportLabels::withUnit("length_m", "m"),
                      true, triangles};
      PlotLine speed{{},   {},       speedColour, triangles ? QString() : ReportLabels::withUnit("speed_mps", "m/s"),
                     true, triangles};
      for (const StrideResult& s : strides) {
        if (s.flags.any()) continue;
        length.x.push_back(s.end_s + offset_s);
        length.y.push_back(s.length_m);
        if (s.speed_mps) {
          speed.x.push_back(s.end_s + offset_s);
          speed.y.push_back(*s.speed_mps);
        }
      }
      plot.lines.push_back(length);
      plot.lines.push_back(speed);
    };
    foot(m_a.strides, 0, false);
    if (bothFeet) foot(m_c.otherFootStrides, *m_c.otherFootOffset_s, true);
    return plot;
  }

  // The gait phases, the mean cycles and the strides over the walk: kPlotsPageMm from `y` down.
  static constexpr double kPlotsPageMm = 8 + 3 * 66 + 5;
  void plotsPage(double y) {
    heading(y, tr("Gait phases and gait cycle"));
    y += 8;
    const double w = kPageWidthMm - 2 * kMarginMm;
    paintPlot(m_p, box(kMarginMm, y, w, 62), gaitPhasePlot(), m_mm);
    y += 66;
    paintPlot(m_p, box(kMarginMm, y, w / 2 - 2, 62), cyclePlot(m_a.pitchAngle_rad, tr("Foot pitch"), tr("deg")), m_mm);
    paintPlot(m_p, box(kMarginMm + w / 2 + 2, y, w / 2 - 2, 62),
              cyclePlot(m_a.pitchRate_radps, tr("Pitch rate"), tr("deg/s")), m_mm);
    y += 66;
    paintPlot(m_p, box(kMarginMm, y, w, 62), perStridePlot(), m_mm);
    y += 66;
    text(kMarginMm, y, w,
         tr("HS heel strike, FF foot-flat, HO heel-off, TO toe-off (Sabatini et al. 2005). Pitch: toes up positive."),
         7.5, false, Qt::AlignLeft, Qt::darkGray);
  }

  // The foot path from above, coloured by speed, with the foot-flat positions and a grid (1 m squares, larger
  // for a long walk: floorGrid).
  void paintTopView(const QRectF& area) {
    const auto& pos = m_a.navigation.position_m;
    if (pos.empty()) return;
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& p : pos) {
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
    }
    const FloorGrid g = floorGrid(x0, x1, y0, y1);
    x0 = g.x0;
    x1 = g.x1;
    y0 = g.y0;
    y1 = g.y1;
    const double scale = std::min(area.width() / (x1 - x0), area.height() / (y1 - y0));
    const QPointF origin(area.center().x() - scale * (x0 + x1) / 2, area.center().y() + scale * (y0 + y1) / 2);
    auto at = [&](const Eigen::Vector3d& p) { return QPointF(origin.x() + scale * p.x(), origin.y() - scale * p.y()); };
    m_p.setPen(QPen(QColor(0xdd, 0xe1, 0xe6), mm(0.15)));
    for (double x : g.xs) m_p.drawLine(at({x, y0, 0}), at({x, y1, 0}));
    for (double y : g.ys) m_p.drawLine(at({x0, y, 0}), at({x1, y, 0}));
    double top = 0.1;
    for (const auto& v : m_a.navigation.velocity_mps) top = std::max(top, v.norm());
    const std::size_t stride = std::max<std::size_t>(1, pos.size() / 4000);
    for (std::size_t i = stride; i < pos.size(); i += stride) {
      const double s = std::clamp(m_a.navigation.velocity_mps[i].norm() / top, 0.0, 1.0);
      m_p.setPen(QPen(QColor::fromHsvF(static_cast<float>(0.66 * (1 - s)), 0.85f, 0.85f), mm(0.5)));
      m_p.drawLine(at(pos[i - stride]), at(pos[i]));
    }
    // The foot-flats' dots: 0.7 mm, and at most a quarter of the shortest stride on the page (strides under
    // 0.3 m counted as 0.3 m): a long walk's dots ran into a black line over the path's colours.
    double strideOnPage = 1e300;
    for (const StrideResult& st : m_a.strides)
      strideOnPage = std::min(strideOnPage, std::max(st.length_m, 0.3) * scale);
    const double dot = std::min(mm(0.7), strideOnPage / 4);
    m_p.setPen(Qt::NoPen);
    m_p.setBrush(kInk);
    for (const StanceEvents& e : m_a.events) m_p.drawEllipse(at(pos[e.stance.first]), dot, dot);
    m_p.setBrush(Qt::NoBrush);
    text(area.left() / m_mm, area.bottom() / m_mm - kRowMm, 120,
         tr("Top view; grid %1 m; colour: speed, blue slow to red fast; dots: foot-flat").arg(g.step_m), 7.5, false,
         Qt::AlignLeft, Qt::darkGray);
  }

  void strideTableHeader(double& y) {
    const auto& columns = strideColumns();
    const double w = (kPageWidthMm - 2 * kMarginMm - 26) / static_cast<double>(columns.size());
    for (std::size_t c = 0; c < columns.size(); ++c) {
      columnHeading(kMarginMm + static_cast<double>(c) * w, y, w - 0.8, kTableHeaderMm,
                    ReportLabels::withUnit(columns[c].key, columns[c].unit), 6, Qt::AlignVCenter);
    }
    text(kPageWidthMm - kMarginMm - 24, y + kTableHeaderMm - kRowMm, 24, tr("Flags"), 6, true);
    y += kTableHeaderMm;
    rule(y);
  }

  void strideRow(double y, const StrideResult& s, bool shaded) {
    const auto& columns = strideColumns();
    const double w = (kPageWidthMm - 2 * kMarginMm - 26) / static_cast<double>(columns.size());
    if (shaded) shade(y);
    const QColor colour = s.flags.any() ? QColor(Qt::darkGray) : kInk;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::optional<double> v =
          columns[c].key == "index" ? std::optional<double>(static_cast<double>(s.index + 1)) : columns[c].value(s);
      text(kMarginMm + static_cast<double>(c) * w, y, w, QString::fromStdString(formatValue(v, columns[c].decimals)), 7,
           false, Qt::AlignRight, colour);
    }
    text(kPageWidthMm - kMarginMm - 24, y, 24, ReportLabels::flags(s.flags), 6.5, false, Qt::AlignLeft, colour);
  }

  void pathAndTablePages() {
    double y = kMarginMm;
    heading(y, tr("Foot path"));
    y += 8;
    const QRectF area = box(kMarginMm, y, kPageWidthMm - 2 * kMarginMm, 110);
    if (!m_c.path3d.isNull()) {
      const QImage img = m_c.path3d.scaled(area.size().toSize(), Qt::KeepAspectRatio, Qt::SmoothTransformation);
      m_p.drawImage(QPointF(area.center().x() - img.width() / 2.0, area.top()), img);
    } else {
      paintTopView(area);
    }
    y += 114;
    heading(y, tr("Stride table"));
    y += 8;
    strideTableHeader(y);
    int onPage = 0;
    int capacity = m_rowsFirstTablePage;
    for (std::size_t k = 0; k < m_a.strides.size(); ++k) {
      if (onPage == capacity) {
        newPage();
        y = kMarginMm;
        strideTableHeader(y);
        onPage = 0;
        capacity = m_rowsPerTablePage;
      }
      strideRow(y, m_a.strides[k], k % 2 == 1);
      y += kRowMm;
      ++onPage;
    }
  }

  const FootAnalysis& m_a;
  int m_rowsFirstTablePage = 0;
  int m_rowsPerTablePage = 0;
};

}  // namespace

Result<void> writeReportPdf(const QString& path, const FootAnalysis& analysis, const ReportContext& context) {
  ReportContext withResult = context;
  withResult.protocolResult = ReportLabels::protocolResult(context.protocol.toStdString(), progressOf(analysis));
  return writePdfAtomically(path, QStringLiteral("Passo gait report %1").arg(context.patientId), [&](QPdfWriter& pdf) {
    ReportWriter writer(pdf, analysis, withResult);
    writer.write();
    return writer.ok();
  });
}

}  // namespace passo
