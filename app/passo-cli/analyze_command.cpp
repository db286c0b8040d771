// passo-cli analyze WALK.csv [--calibration cal.json] [--placement foot_right|shank_*|thigh_*|waist]
//                   [--leg-length --height --sensor-height --model-k --length-model] [--json] [--csv]
//                   [--summary-csv] [--pdf report.pdf --patient --age --sex --protocol --clinician --interpretation
//                   --language]
//                   [--other-foot OTHER.csv [--other-calibration cal.json]]
#include <iostream>

#include "analysis_run.h"
#include "commands.h"
#include "io/summary_csv.h"
#include "io/text_file.h"
#include "patient_models.h"

namespace passo::cli {

int analyze(const AnalyzeOptions& o) {
#ifndef PASSO_HAVE_REPORT
  if (!o.pdfOut.empty()) return badInput("--pdf: this passo-cli was built without the report (Qt 6 Gui)");
#endif
  if (!o.interpretation.empty() && o.pdfOut.empty())
    return badInput("--interpretation needs --pdf: it is printed in the report");
  if (o.language != "en" && o.pdfOut.empty()) {
    return badInput("--language needs --pdf: it is the report's (the JSON and CSV keep the interface's keys)");
  }
  if (o.age > 0 && o.sex.empty()) return badInput("--age needs --sex: the normative bands are per age and sex");
  if (!o.otherFootCalibration.empty() && o.otherFootFile.empty()) {
    return badInput("--other-calibration needs --other-foot: it is the other foot's sensor's calibration");
  }
  std::string placement;
  AppliedCalibration calibration;
  auto si = siRecordingFile(o.walk, o.calibration, o.placement, placement, o.workspace, &calibration);
  if (!si) return badInput(si.error().describe());
  ModelOptions model = o.model;
  if (!o.thighFile.empty()) {
    if (auto ok = addThighRecording(o.thighFile, *si, model); !ok) return badInput(ok.error().describe());
  }
  if (!o.modelFile.empty()) {
    if (auto ok = applyModelFile(o.modelFile, placement, model); !ok) return badInput(ok.error().describe());
  }
  if (!o.workspace.empty() && !placement.starts_with("foot_")) {
    if (o.patient.empty()) return badInput("--workspace needs --patient: whose record and model to use");
    auto used = applyPatientModel(o.workspace, o.patient, placement, model);
    if (!used) return badInput(used.error().describe());
    std::cerr << "passo-cli: " << o.patient << ": " << *used << '\n';
  }
  FootAnalysisSettings foot;
  if (o.stanceDetector == "gyro") foot.zeroVelocity.detector = StanceDetector::GyroThreshold;
  auto run = analyzeRecording(*si, placement, model, o.walk, foot);
  if (!run) return badInput(run.error().describe());
  run->protocol = o.protocol;
  if (!o.otherFootFile.empty()) {
    auto other = analyzeOtherFoot(o.otherFootFile, o.otherFootCalibration, *si, placement, o.workspace, foot);
    if (!other) return badInput(other.error().describe());
    run->setOtherFoot(std::move(*other));
  }
  if (o.treadmill) {
    if (!run->foot) return badInput("--treadmill: belt speed and incline come from a foot sensor");
    run->treadmill = treadmillEstimate(*run->foot, o.from_s >= 0 ? std::optional(o.from_s) : std::nullopt,
                                       o.to_s >= 0 ? std::optional(o.to_s) : std::nullopt);
    if (!run->treadmill) return badInput(o.walk + ": --treadmill: no stride in the summary inside the window");
    std::cerr << "passo-cli: treadmill: belt " << 3.6 * run->treadmill->beltSpeed_mps << " km/h, incline "
              << run->treadmill->inclinePct << " % over " << run->treadmill->strides << " strides\n";
  }
  for (const std::string& w : run->warnings()) std::cerr << "passo-cli: warning: " << w << '\n';
  if (run->otherFoot) {
    for (const std::string& w : run->otherFoot->analysis.warnings) {
      std::cerr << "passo-cli: warning: --other-foot: " << w << '\n';
    }
  }
  if (auto ok = writeAnalysisOutputs(*run, o.walk, o.jsonOut, o.csvOut); !ok) {
    return badInput(ok.error().describe());
  }
  if (!o.summaryCsvOut.empty()) {
    auto json = run->json(o.walk);
    const std::string text = summaryCsvHeader() + "\n" + summaryCsvCells(json["summary"], json["symmetry"]) + "\n";
    if (auto ok = writeFileAtomically(o.summaryCsvOut, text); !ok) return badInput(ok.error().describe());
  }
#ifdef PASSO_HAVE_REPORT
  if (!o.pdfOut.empty()) {
    if (auto ok = writeReport(o, *run, calibration); !ok) {
      return badInput(ok.error().describe());
    }
  }
#endif
  std::cerr << "passo-cli: " << run->describe() << '\n';
  return kExitOk;
}

}  // namespace passo::cli
