#pragma once

#include <QColor>
#include <QCoreApplication>
#include <QPainter>
#include <QPdfWriter>
#include <QString>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "estimation/error.h"
#include "estimation/report_values.h"
#include "report_pdf.h"
#include "report_plot.h"

namespace passo {

// The page machinery the reports share (the foot's and the other placements'): A4 in millimetres, the
// header block, headings, wrapped text, rules, the footer with "Page i of N" and the signature box.
class ReportPainter {
  Q_DECLARE_TR_FUNCTIONS(ReportPainter)

 public:
  static constexpr double kPageWidthMm = 210;
  static constexpr double kPageHeightMm = 297;
  static constexpr double kMarginMm = 16;
  static constexpr double kRowMm = 5.2;
  static constexpr double kTextWidthMm = kPageWidthMm - 2 * kMarginMm;

  ReportPainter(QPdfWriter& pdf, const ReportContext& context);
  virtual ~ReportPainter() = default;

 protected:
  QFont font(double points, bool bold = false) const;
  [[nodiscard]] double mm(double v) const { return v * m_mm; }
  [[nodiscard]] QRectF box(double x, double y, double w, double h) const { return {mm(x), mm(y), mm(w), mm(h)}; }
  void text(double x, double y, double w, const QString& s, double points = 9, bool bold = false,
            Qt::Alignment align = Qt::AlignLeft, const QColor& colour = ink());
  // Text wrapped to the width; returns the height it took, in mm.
  double paragraph(double x, double y, double w, const QString& s, double points = 8.5, const QColor& colour = ink());
  // A header row's value: one line as text() draws it, wrapped under itself when longer; the row's height.
  double rowText(double x, double y, double w, const QString& s);
  void rule(double y);
  // A table column's heading in its box, right-aligned and wrapped; the type shrinks from `points` (down to
  // 4.5) until its longest word fits the width and its lines the height: German's compound words
  // ("Doppelschrittlänge") do not wrap, and had run into their neighbours.
  void columnHeading(double x, double y, double w, double h, const QString& label, double points,
                     Qt::Alignment vertical);
  void heading(double y, const QString& s);
  void newPage();
  void footer();
  // The coloured title band and the patient/session/recording lines (the recording's samples, rate and
  // duration); returns where the page goes on.
  double titleAndHeader(const QString& subtitle, std::size_t samples, double rateHz, double duration_s);
  // The clinician's part: interpretation and signature, at the foot of the first page, from here down.
  static constexpr double kSignatureTopMm = kPageHeightMm - kMarginMm - 62;
  void signature();
  void interpretation(const QRectF& area);  // the clinician's text, in the signature's box
  // The analysis's warnings, one paragraph each, or "No warnings."; those that would run past the page's
  // text (into the signature block on the first page) are counted in one line instead (the analysis JSON
  // has every one).
  void warnings(double& y, const std::vector<std::string>& warnings);
  // The first page's last section (strides, flags and warnings) and the signature block: the section, its
  // heading and `body`, below `y` when it starts with room above the signature; else the first page says
  // where it is and ends with the signature, and the section gets a page of its own (the report grows by a
  // page: call it on the first page, before its footer is drawn). A long summary with both feet's
  // comparison and the patient's age and sex had run the section into the signature block. `nextMm`: the
  // height of the next page's content; when the section went to page 2 and that fits under it, it shares
  // page 2 (no page of its own: two feet's report had a page with three lines on it) and this returns
  // true: draw it from `y`, with no new page. The body must draw with paragraph() alone (it is measured
  // first, heightOf()).
  bool lastSectionOfTheFirstPage(double& y, const QString& title, const std::function<void(double&)>& body,
                                 double nextMm = -1);
  // The height `body` takes from `y` down, measured without drawing (paragraph() draws nothing meanwhile).
  double heightOf(const std::function<void(double&)>& body, double y);
  // A row's light background (tables shade every other row).
  void shade(double y);
  // The summary against the normal ranges: parameter, mean, SD, CV, band, strides; `notes` under it (the
  // band's source is added).
  void summaryTable(double& y, const std::vector<SummaryItem>& items, QString notes);
  // Both feet: each mean, left and right, and their symmetry index (gait_symmetry.h), with how to read it.
  // Left / right means and their symmetry index; `note` under it says where they come from.
  void symmetryTable(double& y, const std::vector<SymmetryItem>& items, const QString& note);

  // Whether the report ends with the patient's visits (two analysed or more), and that page: a table of
  // every visit's key parameters and left / right indices, this one's in bold, and the speed and stride
  // length over the days since the first.
  [[nodiscard]] bool hasVisitsPage() const;
  void visitsPage();
  [[nodiscard]] Plot visitsPlot(const std::vector<std::size_t>& rows) const;

  static QColor ink() { return {0x20, 0x24, 0x2a}; }
  static QColor accent() { return {0x1f, 0x5f, 0x99}; }
  static QColor ruleColour() { return {0xc8, 0xcd, 0xd3}; }
  static QColor warningColour() { return {0xa3, 0x3a, 0x00}; }

  QPdfWriter& m_pdf;
  const ReportContext& m_c;
  QPainter m_p;
  double m_mm;
  int m_page = 1;
  int m_pages = 0;                          // set before the first page is painted: the footers say "of N"
  double m_textBottomMm = kSignatureTopMm;  // where this page's text must end
  bool m_measuring = false;                 // heightOf(): paragraph() measures, draws nothing
};

// Writes a PDF through a temporary file (complete or absent): A4, no printer margins, 300 dpi; `paint`
// draws the pages and says whether it could.
Result<void> writePdfAtomically(const QString& path, const QString& title,
                                const std::function<bool(QPdfWriter&)>& paint);

}  // namespace passo
