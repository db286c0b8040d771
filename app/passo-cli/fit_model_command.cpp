// passo-cli fit-model WALK.csv --placement waist|shank_*|thigh_* --distance M [--leg-length/--height/
//                     --sensor-height] -o model.json
// passo-cli fit-model SLOW.csv NORMAL.csv FAST.csv --speed-regression --distance M -o regression.json
#include <iostream>

#include "commands.h"
#include "estimation/placement_analysis.h"
#include "estimation/stride_models.h"
#include "io/json_util.h"
#include "io/text_file.h"
#include "patient_models.h"

namespace passo::cli {

namespace {

// The measures the models need: the command line's, the thigh's recording, and what the patient record adds.
Result<ModelOptions> measuresFor(const FitModelOptions& o) {
  ModelOptions measures = o.model;
  if (!o.thighFile.empty()) {
    if (o.walks.size() != 1) return fail("fit-model: --thigh goes with one calibration walk, its shank's");
    std::string placement;
    auto shank = siRecordingFile(o.walks.front(), o.calibration, o.placement, placement);  // its time base
    if (!shank) return tl::unexpected(shank.error());
    if (auto ok = addThighRecording(o.thighFile, *shank, measures); !ok) return tl::unexpected(ok.error());
  }
  if (!o.workspace.empty()) {
    auto body = patientBody(o.workspace, o.patient);
    if (!body) return tl::unexpected(body.error());
    if (!measures.body.height_m) measures.body.height_m = body->height_m;
    if (!measures.body.legLength_m) measures.body.legLength_m = body->legLength_m;
  }
  return measures;
}

// The model's constant K from one walk of known distance.
int fitConstant(const FitModelOptions& o, const ModelOptions& measures) {
  if (o.walks.size() != 1) {
    return badInput("fit-model: one calibration walk (or --speed-regression with three or more at different paces)");
  }
  const std::string& walk = o.walks.front();
  const double distance = o.distances_m.front();
  std::string placement;
  auto si = siRecordingFile(walk, o.calibration, o.placement, placement);
  if (!si) return badInput(si.error().describe());
  if (placement.starts_with("foot_")) {
    return badInput("fit-model: a foot sensor measures its strides directly; the models are for shank, thigh, waist");
  }
  auto lengths = calibrationWalkLengths(*si, placement, measures);
  if (!lengths) return badInput(walk + ": " + lengths.error().message);
  auto k = fitModelConstant(*lengths, distance);
  if (!k) return badInput(walk + ": " + k.error().message);
  const std::string model = lengthModelName(placement, measures);
  nlohmann::ordered_json j = {{"format", "passo-gait-model"}, {"version", 1},  {"placement", placement},
                              {"length_model", model},        {"k", *k},       {"distance_m", distance},
                              {"segments", lengths->size()},  {"source", walk}};
  if (!o.out.empty()) {
    if (auto ok = writeFileAtomically(o.out, j.dump(2) + "\n"); !ok) return badInput(ok.error().describe());
  }
  if (!o.workspace.empty()) {
    GaitModel stored;
    stored.placement = placement;
    stored.lengthModel = model;
    stored.k = *k;
    stored.distance_m = distance;
    stored.source = walk;
    if (auto ok = storePatientModel(o.workspace, o.patient, stored); !ok) return badInput(ok.error().describe());
  }
  std::cerr << "passo-cli: K = " << *k << " from " << lengths->size() << (placement == "waist" ? " steps" : " strides")
            << " over " << distance << " m\n";
  return kExitOk;
}

// The seed's walking-speed calibration: each walk's mean speed and stride length over its known distance,
// and the person's line L = a V + b through them.
int fitRegression(const FitModelOptions& o, const ModelOptions& measures) {
  if (o.walks.size() < 3) return badInput("--speed-regression: three or more walks at different paces");
  std::vector<double> speeds, lengths;
  std::string placement;
  nlohmann::ordered_json walks = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < o.walks.size(); ++i) {
    std::string thisPlacement;
    auto si = siRecordingFile(o.walks[i], o.calibration, o.placement, thisPlacement);
    if (!si) return badInput(si.error().describe());
    if (thisPlacement.starts_with("foot_")) return badInput(o.walks[i] + ": the regression is for shank, thigh, waist");
    if (!placement.empty() && thisPlacement != placement) {
      return badInput(o.walks[i] + ": " + thisPlacement + ", the other walks are " + placement);
    }
    placement = thisPlacement;
    const double distance = o.distances_m.size() == 1 ? o.distances_m.front() : o.distances_m[i];
    auto point = calibrationWalkPoint(*si, placement, measures, distance);
    if (!point) return badInput(o.walks[i] + ": " + point.error().message);
    speeds.push_back(point->speed_mps);
    lengths.push_back(point->strideLength_m);
    walks.push_back({{"source", o.walks[i]},
                     {"distance_m", distance},
                     {"speed_mps", point->speed_mps},
                     {"stride_length_m", point->strideLength_m}});
  }
  auto r = fitSpeedRegression(speeds, lengths);
  if (!r) return badInput("--speed-regression: " + r.error().message);
  nlohmann::ordered_json j = {{"format", "passo-gait-model"},
                              {"version", 1},
                              {"placement", placement},
                              {"length_model", "speed-regression"},
                              {"slope_m_per_mps", r->slope},
                              {"intercept_m", r->intercept},
                              {"r2", r->r2},
                              {"walks", walks}};
  if (!o.out.empty()) {
    if (auto ok = writeFileAtomically(o.out, j.dump(2) + "\n"); !ok) return badInput(ok.error().describe());
  }
  if (!o.workspace.empty()) {
    GaitModel stored;
    stored.placement = placement;
    stored.lengthModel = "speed-regression";
    stored.speedRegression = *r;
    std::string sources;
    for (const auto& w : walks) {
      stored.distance_m += w["distance_m"].get<double>();
      sources += (sources.empty() ? "" : ", ") + w["source"].get<std::string>();
    }
    stored.source = sources;
    if (auto ok = storePatientModel(o.workspace, o.patient, stored); !ok) return badInput(ok.error().describe());
  }
  std::cerr << "passo-cli: L = " << r->slope << " V + " << r->intercept << " (r2 " << r->r2 << ") from "
            << o.walks.size() << " walks\n";
  return kExitOk;
}

}  // namespace

int fitModel(const FitModelOptions& o) {
  if (o.out.empty() && o.workspace.empty()) return badInput("fit-model: -o FILE or --workspace W --patient P");
  if (!o.workspace.empty() && o.patient.empty()) return badInput("--workspace needs --patient: whose model it is");
  if (o.distances_m.size() != 1 && o.distances_m.size() != o.walks.size()) {
    return badInput("--distance: one for all the walks, or one for each");
  }
  auto measures = measuresFor(o);
  if (!measures) return badInput(measures.error().describe());
  return o.speedRegression ? fitRegression(o, *measures) : fitConstant(o, *measures);
}

Result<void> applyModelFile(const std::string& file, const std::string& placement, ModelOptions& model) {
  auto text = readTextFile(file);
  if (!text) return tl::unexpected(text.error());
  auto j = parseJson(*text, file);
  if (!j) return tl::unexpected(j.error());
  const std::string fileModel = j->value("length_model", "");
  const bool regression = fileModel == "speed-regression";
  const bool wellFormed =
      regression ? (*j)["slope_m_per_mps"].is_number() && (*j)["intercept_m"].is_number() : (*j)["k"].is_number();
  if (j->value("format", "") != "passo-gait-model" || !wellFormed) {
    return fail("not a passo-gait-model file (passo-cli fit-model writes them)", file);
  }
  const std::string forPlacement = j->value("placement", "");
  if (!placement.empty() && forPlacement != placement) {
    return fail("this model is for " + forPlacement + ", not " + placement, file);
  }
  if (regression) {  // any placement's strides take their length from their time through it
    SpeedRegression r;
    r.slope = (*j)["slope_m_per_mps"].get<double>();
    r.intercept = (*j)["intercept_m"].get<double>();
    r.r2 = j->value("r2", 0.0);
    model.speedRegression = r;
    return {};
  }
  if (!constantApplies(placement, model, fileModel)) {
    return fail("this constant is for the " + fileModel + " model, not the " + lengthModelName(placement, model) +
                    " model of this analysis",
                file);
  }
  model.k = (*j)["k"].get<double>();
  if (forPlacement == "waist") model.lengthModel = fileModel;
  return {};
}

}  // namespace passo::cli
