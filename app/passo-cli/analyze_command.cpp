// passo-cli analyze WALK.csv [--calibration cal.json] [--placement foot_right] [--json] [--csv] [--pdf]
#include <iostream>

#include "commands.h"
#include "estimation/calibration.h"
#include "estimation/foot_analysis.h"
#include "io/analysis_json.h"
#include "io/calibration_json.h"
#include "io/recording_csv.h"
#include "io/stride_csv.h"
#include "io/text_file.h"

namespace passo::cli {

int analyze(const AnalyzeOptions& o) {
  if (!o.pdfOut.empty()) return badInput("--pdf: the PDF report is not implemented yet");
  if (!o.placement.empty() && !isKnownPlacement(o.placement))
    return badInput("unknown placement '" + o.placement + "'");
  auto rec = readRecordingCsv(o.walk);
  if (!rec) return badInput(rec.error().describe());
  // Placement: the option, else the recording's header, else a foot (interfaces.md: never guessed from
  // the file name).
  const std::string placement = !o.placement.empty()      ? o.placement
                                : !rec->placement.empty() ? rec->placement
                                                          : "foot_right";
  if (placement.rfind("foot_", 0) != 0) {
    return badInput("placement " + placement + ": only foot placements are analysed so far");
  }
  Result<Recording> si = tl::unexpected(Error{});
  if (!o.calibration.empty()) {
    auto cal = readCalibrationJson(o.calibration);
    if (!cal) return badInput(cal.error().describe());
    si = applyCalibration(*rec, *cal);
  } else {
    si = toSi(*rec);
  }
  if (!si) return badInput(o.walk + ": " + si.error().describe());
  auto analysis = analyzeFoot(*si);
  if (!analysis) return badInput(o.walk + ": " + analysis.error().describe());
  for (const std::string& w : analysis->warnings) std::cerr << "passo-cli: warning: " << w << '\n';

  // Every output is complete or absent: each goes through a temporary file and a rename.
  if (!o.jsonOut.empty()) {
    if (auto ok = writeFileAtomically(o.jsonOut, analysisJson(*analysis, o.walk).dump(2) + "\n"); !ok) {
      return badInput(ok.error().describe());
    }
  }
  if (!o.csvOut.empty()) {
    if (auto ok = writeFileAtomically(o.csvOut, formatStrideCsv(*analysis)); !ok)
      return badInput(ok.error().describe());
  }
  const GaitSummary& s = analysis->summary;
  std::cerr << "passo-cli: " << s.stridesFound << " strides (" << s.strides << " in the summary), " << s.distance_m
            << " m\n";
  return kExitOk;
}

}  // namespace passo::cli
