#include "report_painter.h"

#include <algorithm>
#include <array>

#include <QDateTime>
#include <QFileInfo>
#include <QPageSize>
#include <QRegularExpression>
#include <QSaveFile>

#include "core_text.h"
#include "estimation/version.h"
#include "report_labels.h"
#include "report_plot.h"

namespace passo {

ReportPainter::ReportPainter(QPdfWriter& pdf, const ReportContext& context)
    : m_pdf(pdf), m_c(context), m_mm(pdf.resolution() / 25.4) {}

QFont ReportPainter::font(double points, bool bold) const {
  QFont f(QStringLiteral("DejaVu Sans"));
  f.setPointSizeF(points);
  f.setBold(bold);
  return f;
}

void ReportPainter::text(double x, double y, double w, const QString& s, double points, bool bold, Qt::Alignment align,
                         const QColor& colour) {
  m_p.setFont(font(points, bold));
  m_p.setPen(colour);
  m_p.drawText(box(x, y, w, kRowMm), align | Qt::AlignVCenter, s);
}

double ReportPainter::paragraph(double x, double y, double w, const QString& s, double points, const QColor& colour) {
  m_p.setFont(font(points));
  m_p.setPen(colour);
  const QRectF bounds = m_p.boundingRect(box(x, y, w, 200), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, s);
  if (!m_measuring) m_p.drawText(box(x, y, w, 200), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, s);
  return bounds.height() / m_mm + 1.2;
}

double ReportPainter::rowText(double x, double y, double w, const QString& s) {
  m_p.setFont(font(9));
  m_p.setPen(ink());
  constexpr auto flags = Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap;
  const double h = m_p.boundingRect(box(x, y, w, 200), flags, s).height() / m_mm;
  const double top = std::max(0.0, (kRowMm - h) / 2);  // one line: centred in its row, as text() draws it
  m_p.drawText(box(x, y + top, w, 200), flags, s);
  return std::max(kRowMm, h + 1.2);
}

void ReportPainter::columnHeading(double x, double y, double w, double h, const QString& label, double points,
                                  Qt::Alignment vertical) {
  const QRectF area = box(x, y, w, h);
  const auto flags = Qt::AlignRight | vertical | Qt::TextWordWrap;
  for (; points > 4.5; points -= 0.25) {
    m_p.setFont(font(points, true));
    const QFontMetricsF fm(m_p.font(), m_p.device());
    // A soft hyphen (U+00AD, in the translations of long compounds) is a place to break a word too.
    const QStringList words = label.split(QRegularExpression(QStringLiteral("[ \\x{00AD}]")), Qt::SkipEmptyParts);
    const bool wordsFit = std::all_of(words.begin(), words.end(),
                                      [&](const QString& word) {  // with the hyphen a break may add
                                        return fm.horizontalAdvance(word + QLatin1Char('-')) <= area.width();
                                      });
    if (wordsFit && m_p.boundingRect(area, flags, label).height() <= area.height()) break;
  }
  m_p.setFont(font(points, true));
  m_p.setPen(ink());
  m_p.drawText(area, flags, label);
}

void ReportPainter::rule(double y) {
  m_p.setPen(QPen(ruleColour(), mm(0.25)));
  m_p.drawLine(QPointF(mm(kMarginMm), mm(y)), QPointF(mm(kPageWidthMm - kMarginMm), mm(y)));
}

void ReportPainter::heading(double y, const QString& s) {
  text(kMarginMm, y, kTextWidthMm, s, 11, true, Qt::AlignLeft, accent());
}

void ReportPainter::shade(double y) {
  m_p.fillRect(box(kMarginMm, y, kTextWidthMm, kRowMm), QColor(0xf2, 0xf4, 0xf7));
}

void ReportPainter::summaryTable(double& y, const std::vector<SummaryItem>& items, QString notes) {
  const std::vector<double> cols{kMarginMm,      kMarginMm + 52,  kMarginMm + 76,
                                 kMarginMm + 94, kMarginMm + 110, kMarginMm + 164};
  const QStringList titles{tr("Parameter"), tr("Mean"), tr("SD"), tr("CV %"), tr("Normal range ¹"), tr("Strides")};
  for (int i = 0; i + 1 < titles.size(); ++i) text(cols[static_cast<std::size_t>(i)], y, 50, titles[i], 8.5, true);
  // The counts' title ends where they do, at the right margin ("Doppelschritte" ran past it).
  text(kMarginMm + kTextWidthMm - 40, y, 40, titles.back(), 8.5, true, Qt::AlignRight);
  y += kRowMm;
  rule(y);
  bool shaded = false;
  QString bandSource;
  for (const SummaryItem& item : items) {
    if (shaded) shade(y);
    shaded = !shaded;
    text(cols[0], y, 52, ReportLabels::withUnit(item.key, item.unit));
    text(cols[1], y, 22, QString::fromStdString(formatValue(item.value, item.decimals)), 9, true);
    text(cols[2], y, 18, QString::fromStdString(formatValue(item.sd, item.decimals)));
    text(cols[3], y, 16, QString::fromStdString(formatValue(item.cvPct, 1)));
    QString band = QStringLiteral("—");
    bool outside = false;
    if (item.band) {
      const bool inside = item.value && *item.value >= item.band->low() && *item.value <= item.band->high();
      outside = item.value && !inside;
      band = QStringLiteral("%1 – %2  %3 ¹")
                 .arg(item.band->low(), 0, 'f', item.decimals)
                 .arg(item.band->high(), 0, 'f', item.decimals)
                 .arg(!item.value ? QString()
                      : inside    ? tr("within")
                                  : tr("outside"));
      bandSource = QString::fromStdString(item.band->source);
    }
    text(cols[4], y, 54, band, 8.5, outside);
    text(cols[5], y, 14, QString::number(item.n), 9, false, Qt::AlignRight);
    y += kRowMm;
  }
  rule(y);
  y += 1.5;
  if (!bandSource.isEmpty()) {
    notes += QStringLiteral("  ¹ ") +
             tr("Normal range: mean ± 1 SD of healthy adults of this age decade and sex, comfortable speed (%1).")
                 .arg(bandSource);
  } else if (!m_c.demographics) {
    notes += QStringLiteral("  ") + tr("No normative band: age and sex not given.");
  }
  y += paragraph(kMarginMm, y, kTextWidthMm, notes, 7.5, Qt::darkGray);
}

void ReportPainter::symmetryTable(double& y, const std::vector<SymmetryItem>& items, const QString& note) {
  const std::vector<double> cols{kMarginMm, kMarginMm + 52, kMarginMm + 76, kMarginMm + 100};
  const QStringList titles{tr("Left / right"), tr("Left"), tr("Right"), tr("Symmetry index (%)")};
  for (int i = 0; i < titles.size(); ++i) text(cols[static_cast<std::size_t>(i)], y, 50, titles[i], 8.5, true);
  y += kRowMm;
  rule(y);
  bool shaded = false;
  for (const SymmetryItem& item : items) {
    if (shaded) shade(y);
    shaded = !shaded;
    text(cols[0], y, 52, ReportLabels::withUnit(item.key, item.unit));
    text(cols[1], y, 22, QString::fromStdString(formatValue(item.left, item.decimals)), 9, true);
    text(cols[2], y, 22, QString::fromStdString(formatValue(item.right, item.decimals)), 9, true);
    text(cols[3], y, 30, QString::fromStdString(formatValue(item.indexPct, 1)));
    y += kRowMm;
  }
  rule(y);
  y += 1.5;
  y += paragraph(kMarginMm, y, kTextWidthMm,
                 tr("Symmetry index (Robinson et al. 1987): (left - right) / mean of the two x 100 %; 0 is "
                    "symmetric, positive where the left is the larger.") +
                     QStringLiteral(" ") + note,
                 7.5, Qt::darkGray);
}

void ReportPainter::newPage() {
  footer();
  m_pdf.newPage();
  ++m_page;
}

void ReportPainter::footer() {
  const double y = kPageHeightMm - kMarginMm + 4;
  rule(y - 1);
  text(kMarginMm, y, 120,
       tr("Passo %1, algorithm %2 — %3")
           .arg(QString::fromUtf8(programVersion().data(), static_cast<int>(programVersion().size())),
                QString::fromUtf8(algorithmVersion().data(), static_cast<int>(algorithmVersion().size())),
                m_c.patientId.isEmpty() ? tr("no patient") : m_c.patientId),
       7.5, false, Qt::AlignLeft, Qt::darkGray);
  text(kPageWidthMm - kMarginMm - 50, y, 50, tr("Page %1 of %2").arg(m_page).arg(m_pages), 7.5, false, Qt::AlignRight,
       Qt::darkGray);
}

double ReportPainter::titleAndHeader(const QString& subtitle, std::size_t samples, double rateHz, double duration_s) {
  const QString recordingLine =
      tr("%1 samples at %2 Hz, %3 s").arg(samples).arg(rateHz, 0, 'f', 1).arg(duration_s, 0, 'f', 1);
  m_p.fillRect(box(0, 0, kPageWidthMm, 26), accent());
  text(kMarginMm, 7, kTextWidthMm, tr("Gait assessment report"), 17, true, Qt::AlignLeft, Qt::white);
  text(kMarginMm, 15, kTextWidthMm, subtitle, 9, false, Qt::AlignLeft, Qt::white);
  double y = 32;
  const QString sex = !m_c.demographics ? QString() : m_c.demographics->sex == Sex::Female ? tr("female") : tr("male");
  const QString age = m_c.demographics ? tr("%1 years").arg(m_c.demographics->ageYears) : tr("not given");
  std::vector<std::pair<QString, QString>> header{
      {tr("Patient"), m_c.patientId.isEmpty() ? tr("not given") : m_c.patientId},
      {tr("Age, sex"), sex.isEmpty() ? age : age + QStringLiteral(", ") + sex},
      {tr("Session"), m_c.sessionDate.isEmpty() ? tr("not given") : m_c.sessionDate},
      {tr("Test protocol"),
       m_c.protocol.isEmpty() ? tr("free walk") : ReportLabels::protocol(m_c.protocol.toStdString())},
      {tr("Test result"), m_c.protocolResult.isEmpty() ? tr("none for this protocol") : m_c.protocolResult},
      // A foot's recording that does not say which is analysed as the right foot's, as passo-cli does.
      {tr("Sensor placement"), m_c.placement.isEmpty() ? tr("right foot (assumed: the recording does not say)")
                                                       : ReportLabels::placement(m_c.placement.toStdString())},
      {tr("Recording"), QStringLiteral("%1 — %2").arg(QFileInfo(m_c.recordingFile).fileName(), recordingLine)},
  };
  if (!m_c.otherFootRecording.isEmpty()) {  // the strides below are the first foot's; this one is compared
    header.emplace_back(
        tr("Other foot"),
        tr("%1 — in the left / right comparison under the summary").arg(QFileInfo(m_c.otherFootRecording).fileName()));
  }
  header.emplace_back(tr("Calibration"), m_c.calibration);
  header.emplace_back(tr("Clinician"), m_c.clinician);
  // The values start after the widest label, in any language ("Posizione del sensore" filled 40 mm).
  m_p.setFont(font(9, true));
  double labelMm = 40;
  for (const auto& row : header) labelMm = std::max(labelMm, m_p.fontMetrics().horizontalAdvance(row.first) / m_mm + 3);
  for (const auto& [key, value] : header) {
    text(kMarginMm, y, labelMm, key, 9, true);
    y += rowText(kMarginMm + labelMm, y, kTextWidthMm - labelMm, value);  // a Timed Up and Go's phases wrap
  }
  y += 3;
  rule(y);
  return y + 3;
}

void ReportPainter::warnings(double& y, const std::vector<std::string>& list) {
  if (list.empty()) y += paragraph(kMarginMm, y, kTextWidthMm, tr("No warnings."));
  for (std::size_t i = 0; i < list.size(); ++i) {
    // Room for this warning and the count line after it, above the signature block's heading.
    if (i + 1 < list.size() && y + 3 * kRowMm > m_textBottomMm - 2) {
      y += paragraph(
          kMarginMm, y, kTextWidthMm,
          tr("… and %n more warning(s): Review and the analysis JSON (passo-cli analyze --json) list them all.",
             nullptr, static_cast<int>(list.size() - i)),
          8.5, warningColour());
      return;
    }
    y += paragraph(kMarginMm, y, kTextWidthMm, tr("Warning: %1").arg(CoreText::of(list[i])), 8.5, warningColour());
  }
}

double ReportPainter::heightOf(const std::function<void(double&)>& body, double y) {
  m_measuring = true;
  double at = y;
  body(at);
  m_measuring = false;
  return at - y;
}

bool ReportPainter::lastSectionOfTheFirstPage(double& y, const QString& title, const std::function<void(double&)>& body,
                                              double nextMm) {
  constexpr double kLeastMm = 8 + 3 * kRowMm;                          // the heading and three lines
  constexpr double kPageTextBottomMm = kPageHeightMm - kMarginMm - 3;  // above the footer
  constexpr double kGapMm = 6;                                         // between the section and what follows
  bool nextShares = false;
  if (y + kLeastMm > kSignatureTopMm - 2) {
    // Where the section went: under the page's text, or beside the signature's heading when no room is left.
    const QString pointer = tr("%1: on page 2.").arg(title);
    if (y + kRowMm <= kSignatureTopMm - 2) {
      paragraph(kMarginMm, y, kTextWidthMm, pointer);
    } else {
      text(kMarginMm + 70, kSignatureTopMm, kTextWidthMm - 70, pointer, 7.5, false, Qt::AlignRight, Qt::darkGray);
    }
    signature();
    m_textBottomMm = kPageTextBottomMm;  // page 2 has no signature
    nextShares = nextMm >= 0 && kMarginMm + 8 + heightOf(body, kMarginMm + 8) + kGapMm + nextMm <= kPageTextBottomMm;
    if (!nextShares) ++m_pages;
    newPage();
    y = kMarginMm;
  }
  heading(y, title);
  y += 8;
  body(y);
  if (m_page == 1) signature();
  m_textBottomMm = kSignatureTopMm;
  if (nextShares) y += kGapMm;
  return nextShares;
}

void ReportPainter::signature() {
  const double top = kSignatureTopMm;
  heading(top, tr("Clinical interpretation"));
  m_p.setPen(QPen(ruleColour(), mm(0.25)));
  m_p.drawRect(box(kMarginMm, top + 8, kTextWidthMm, 34));
  if (!m_c.interpretation.isEmpty()) interpretation(box(kMarginMm + 2, top + 10, kTextWidthMm - 4, 30));
  // A named clinician signs beside the name; without one, the line takes name and signature by hand. A
  // long name shortens the line to sign on, then is cut itself, before the date's column.
  QString reviewed = m_c.clinician.isEmpty() ? tr("Reviewed by: ____________________")
                                             : tr("Reviewed by: %1, ____________________").arg(m_c.clinician);
  const QFontMetricsF metrics(font(9), m_p.device());
  while (metrics.horizontalAdvance(reviewed) > mm(95) && reviewed.endsWith(QStringLiteral("______"))) reviewed.chop(1);
  text(kMarginMm, top + 48, 95, metrics.elidedText(reviewed, Qt::ElideRight, mm(95)), 9);
  text(kMarginMm + 100, top + 48, 78, tr("Date: ______________"), 9);
}

// The clinician's text in the box: 9 pt, smaller (to 6.5 pt) while it does not fit, then cut with an
// ellipsis where the box ends (the text as typed stays in the Report page).
void ReportPainter::interpretation(const QRectF& area) {
  constexpr auto flags = Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap;
  const QRectF unbounded(area.topLeft(), QSizeF(area.width(), 1e6));
  auto fits = [&](const QString& s) { return m_p.boundingRect(unbounded, flags, s).height() <= area.height(); };
  double points = 9;
  for (; points > 6.5; points -= 0.5) {
    m_p.setFont(font(points));
    if (fits(m_c.interpretation)) break;
  }
  m_p.setFont(font(points));
  m_p.setPen(ink());
  QString shown = m_c.interpretation;
  while (shown.size() > 1 && !fits(shown + QStringLiteral("…"))) shown.chop(std::max<qsizetype>(1, shown.size() / 50));
  if (shown.size() < m_c.interpretation.size()) shown = shown.trimmed() + QStringLiteral("…");
  m_p.drawText(area, flags, shown);
}

namespace {

// The visits' columns: a visit's value (io/visit_history.h), its heading and decimals.
struct VisitColumn {
  const char* key;
  const char* unit;
  int decimals;
  bool symmetryIndex;  // the left / right index of `key`, not its value
};
constexpr std::array<VisitColumn, 6> kVisitColumns{{{"speed_mps", "m/s", 2, false},
                                                    {"stride_length_m", "m", 2, false},
                                                    {"stride_time_s", "s", 2, false},
                                                    {"cadence_strides_per_min", "strides/min", 1, false},
                                                    {"stride_length_m", "%", 1, true},
                                                    {"step_time_s", "%", 1, true}}};
constexpr std::size_t kMaxVisitRows = 30;

std::vector<std::size_t> analysedVisits(const std::vector<Visit>& visits) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < visits.size(); ++i) {
    if (visits[i].summary) out.push_back(i);
  }
  return out;
}

std::optional<double> visitCell(const Visit& v, const VisitColumn& c) {
  return c.symmetryIndex ? visitSymmetryIndex(v, c.key) : visitValue(v, c.key);
}

// Days from the first dated visit; none for a date that is not ISO 8601.
std::optional<double> visitDay(const Visit& v, const QDateTime& first) {
  const QDateTime date = QDateTime::fromString(QString::fromStdString(v.session.date), Qt::ISODate);
  if (!date.isValid() || !first.isValid()) return std::nullopt;
  return static_cast<double>(first.secsTo(date)) / 86400.0;
}

}  // namespace

bool ReportPainter::hasVisitsPage() const {
  return analysedVisits(m_c.visits).size() >= 2;
}

void ReportPainter::visitsPage() {
  std::vector<std::size_t> rows = analysedVisits(m_c.visits);
  double y = kMarginMm;
  heading(y, tr("The patient's visits"));
  y += 8;
  QString note =
      tr("Each visit's analysis as stored in the workspace (as the clinician left it); this report's "
         "in bold. SI: the left / right symmetry index (Robinson et al. 1987), where both feet or the "
         "lower back's steps by side were measured.");
  // The command line's walk is no session of the workspace (SessionRecord id 0): analysed for this report only.
  if (m_c.thisVisit && *m_c.thisVisit < m_c.visits.size() && m_c.visits[*m_c.thisVisit].session.id == 0)
    note +=
        QStringLiteral(" ") + tr("This report's walk is not one of the workspace's sessions: it is stored nowhere.");
  if (rows.size() > kMaxVisitRows) {
    note += QStringLiteral(" ") + tr("The latest %1 of %2 visits.").arg(kMaxVisitRows).arg(rows.size());
    rows.erase(rows.begin(), rows.end() - static_cast<std::ptrdiff_t>(kMaxVisitRows));
  }
  y += paragraph(kMarginMm, y, kTextWidthMm, note, 7.5, Qt::darkGray) + 1;
  const double dateW = 22, protocolW = 38;
  const double w = (kTextWidthMm - dateW - protocolW) / static_cast<double>(kVisitColumns.size());
  constexpr double kHeadingMm = 10;  // three lines of 7.5 pt: "Cadence (strides/min)" wraps
  text(kMarginMm, y + kHeadingMm - kRowMm, dateW, tr("Date"), 7.5, true);
  text(kMarginMm + dateW, y + kHeadingMm - kRowMm, protocolW, tr("Protocol"), 7.5, true);
  for (std::size_t c = 0; c < kVisitColumns.size(); ++c) {
    const VisitColumn& col = kVisitColumns[c];
    const QString title = col.symmetryIndex ? tr("%1 SI (%)").arg(ReportLabels::parameter(col.key))
                                            : ReportLabels::withUnit(col.key, col.unit);
    columnHeading(kMarginMm + dateW + protocolW + static_cast<double>(c) * w, y, w - 1, kHeadingMm, title, 7.5,
                  Qt::AlignBottom);
  }
  y += kHeadingMm + 1;
  rule(y);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Visit& v = m_c.visits[rows[r]];
    const bool bold = m_c.thisVisit == rows[r];
    if (r % 2 == 1) shade(y);
    text(kMarginMm, y, dateW, QString::fromStdString(v.session.date.substr(0, 10)), 7.5, bold);
    text(kMarginMm + dateW, y, protocolW, ReportLabels::protocol(v.session.protocol), 7.5, bold);
    for (std::size_t c = 0; c < kVisitColumns.size(); ++c) {
      const std::optional<double> value = visitCell(v, kVisitColumns[c]);
      text(kMarginMm + dateW + protocolW + static_cast<double>(c) * w, y, w - 1,
           value ? QString::fromStdString(formatValue(value, kVisitColumns[c].decimals)) : QStringLiteral("—"), 7.5,
           bold, Qt::AlignRight);
    }
    y += kRowMm;
  }
  rule(y);
  y += 8;
  paintPlot(m_p, box(kMarginMm, y, kTextWidthMm, 80), visitsPlot(rows), m_mm);
}

Plot ReportPainter::visitsPlot(const std::vector<std::size_t>& rows) const {
  Plot plot;
  plot.title = tr("Speed and stride length over the visits");
  QDateTime first;
  for (std::size_t i : rows) {
    const QDateTime date = QDateTime::fromString(QString::fromStdString(m_c.visits[i].session.date), Qt::ISODate);
    if (date.isValid() && (!first.isValid() || date < first)) first = date;
  }
  plot.xLabel = tr("Days since the first of these visits (%1)").arg(first.date().toString(Qt::ISODate));
  plot.yLabel = tr("m/s, m");
  plot.xMargin = 0.04;  // the first and last visits' points inside the frame
  const std::array<std::pair<const char*, QColor>, 2> lines{
      {{"speed_mps", QColor(0xd3, 0x54, 0x00)}, {"stride_length_m", QColor(0x1f, 0x5f, 0x99)}}};
  for (const auto& [key, colour] : lines) {
    PlotLine line;
    line.colour = colour;
    line.name = ReportLabels::parameter(key);
    for (std::size_t i : rows) {
      const auto day = visitDay(m_c.visits[i], first);
      const auto value = visitValue(m_c.visits[i], key);
      if (!day || !value) continue;
      line.x.push_back(*day);
      line.y.push_back(*value);
    }
    PlotLine points = line;
    points.dots = true;
    points.name.clear();
    plot.lines.push_back(std::move(line));
    plot.lines.push_back(std::move(points));
  }
  return plot;
}

Result<void> writePdfAtomically(const QString& path, const QString& title,
                                const std::function<bool(QPdfWriter&)>& paint) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    return fail("cannot write: " + file.errorString().toStdString(), path.toStdString());
  }
  {
    QPdfWriter pdf(&file);
    pdf.setPageSize(QPageSize(QPageSize::A4));
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    pdf.setResolution(300);
    pdf.setTitle(title);
    pdf.setCreator(QStringLiteral("Passo"));
    if (!paint(pdf)) return fail("cannot paint the report", path.toStdString());
  }
  if (!file.commit()) return fail("cannot write: " + file.errorString().toStdString(), path.toStdString());
  return {};
}

}  // namespace passo
