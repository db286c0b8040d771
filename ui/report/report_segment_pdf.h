#pragma once

#include <QString>

#include "estimation/error.h"
#include "estimation/segment_analysis.h"
#include "report_pdf.h"

namespace passo {

// The gait report for a sensor on a shank, a thigh or the lower back (A4, fonts embedded): the same
// header and signature as the foot's; the summary against the normal range, the event method and the
// stride-length model with its constant; the signal with its initial (and final) contacts over a stretch
// of the longest walking bout; stride time and length over the walk; the stride table. What the
// placement cannot measure is left out, never shown as zero. Complete or absent, as the foot's.
Result<void> writeSegmentReportPdf(const QString& path, const SegmentAnalysis& analysis, const ReportContext& context);

}  // namespace passo
