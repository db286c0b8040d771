#include "io/calibration_json.h"

#include <chrono>
#include <ctime>
#include <filesystem>

#include <Eigen/LU>

#include "io/json_util.h"
#include "io/text_fields.h"
#include "io/text_file.h"

namespace passo {

namespace {

nlohmann::ordered_json splitJson(const Eigen::Matrix3d& gain) {
  const ScaleAndMisalignment s = splitGain(gain);
  return {{"scale", toJson(s.scale)},
          {"misalignment", toJson(s.misalignment)},
          {"axis_angle_deg", toJson(s.axisAngleDeg)},
          {"non_orthogonality_deg", toJson(s.nonOrthogonalityDeg)}};
}

template <class T>
Result<T> unexpectedOf(const Error& e) {
  return tl::unexpected(e);
}

}  // namespace

std::string isoTimestampNow() {
  return isoUtc(std::chrono::system_clock::to_time_t(std::chrono::system_clock::now()));
}

nlohmann::ordered_json accelBlockJson(const AccelCalibration& accel, const AccelCalibrationResult* report) {
  nlohmann::ordered_json j = {{"bias", toJson(accel.bias)},
                              {"gain", toJson(accel.gain)},
                              {"residual_mps2", accel.residualMps2},
                              {"method", accel.method},
                              {"split", splitJson(accel.gain)}};
  if (report) {
    nlohmann::ordered_json poses = nlohmann::ordered_json::array();
    for (const PoseReport& p : report->poses) {
      poses.push_back({{"start_s", p.start_s},
                       {"duration_s", p.duration_s},
                       {"face", p.face >= 0 ? faceName(static_cast<Face>(p.face)) : "none"},
                       {"off_axis_deg", p.offAxisDeg},
                       {"stillness_counts", p.stillness},
                       {"residual_mps2", p.residualMps2}});
    }
    j["report"] = {{"poses", poses}, {"warnings", report->warnings}};
  }
  return j;
}

nlohmann::ordered_json gyroBlockJson(const GyroCalibration& gyro, const GyroCalibrationResult* report) {
  nlohmann::ordered_json j = {{"bias", toJson(gyro.bias)},
                              {"gain", toJson(gyro.gain)},
                              {"method", gyro.method},
                              {"split", splitJson(gyro.gain)}};
  if (gyro.gSensitivity) j["g_sensitivity"] = toJson(*gyro.gSensitivity);
  if (report) {
    nlohmann::ordered_json turns = nlohmann::ordered_json::array();
    for (const TurnReport& t : report->turns) {
      turns.push_back({{"start_s", t.start_s},
                       {"axis", std::string(1, static_cast<char>('x' + t.axis))},
                       {"expected_deg", t.expectedDeg},
                       {"measured_deg", t.measuredDeg}});
    }
    j["report"] = {{"rest_s", report->restS},
                   {"bias_drift_radps", report->biasDriftRadps},
                   {"turns", turns},
                   {"flips", report->flips},
                   {"warnings", report->warnings}};
    if (report->alignmentDeg) j["report"]["alignment_deg"] = *report->alignmentDeg;
  }
  return j;
}

nlohmann::ordered_json magBlockJson(const MagCalibration& mag, const MagCalibrationResult* report) {
  nlohmann::ordered_json j = {{"hard_iron", toJson(mag.hardIron)},
                              {"soft_iron", toJson(mag.softIron)},
                              {"field_uT", mag.fieldUt},
                              {"residual_uT", mag.residualUt},
                              {"method", mag.method}};
  if (report) {
    j["report"] = {{"coverage_pct", report->coveragePct},
                   {"planarity", report->planarity},
                   {"samples_used", report->used},
                   {"samples_rejected", report->rejected},
                   {"warnings", report->warnings}};
  }
  return j;
}

nlohmann::ordered_json calibrationJson(const Calibration& c) {
  nlohmann::ordered_json j = {
      {"format", "passo-calibration"}, {"version", 1}, {"device", c.device}, {"created", c.created}};
  if (c.accel) j["accel"] = accelBlockJson(*c.accel);
  if (c.gyro) j["gyro"] = gyroBlockJson(*c.gyro);
  if (c.mag) j["mag"] = magBlockJson(*c.mag);
  return j;
}

namespace {

Result<Calibration> calibrationFromJson(const nlohmann::ordered_json& j, const std::string& file) {
  if (!j.is_object() || j.value("format", "") != "passo-calibration") {
    return fail("not a Passo calibration file (\"format\": \"passo-calibration\" missing)", file);
  }
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != 1) {
    return fail("unsupported calibration version (this program reads 1)", file);
  }
  Calibration c;
  c.device = j.value("device", "");
  c.created = j.value("created", "");
  auto textField = [](const nlohmann::ordered_json& block) {
    return block.contains("method") && block["method"].is_string() ? block["method"].get<std::string>() : "";
  };
  if (j.contains("accel")) {
    const nlohmann::ordered_json& b = j["accel"];
    auto bias = vectorAt(b, "bias", "accel", file);
    if (!bias) return unexpectedOf<Calibration>(bias.error());
    auto gain = matrixAt(b, "gain", "accel", file);
    if (!gain) return unexpectedOf<Calibration>(gain.error());
    if (std::abs(gain->determinant()) < 1e-12) return fail("accel.gain: the matrix is singular", file);
    c.accel = AccelCalibration{*bias, *gain, b.value("residual_mps2", 0.0), textField(b)};
  }
  if (j.contains("gyro")) {
    const nlohmann::ordered_json& b = j["gyro"];
    auto bias = vectorAt(b, "bias", "gyro", file);
    if (!bias) return unexpectedOf<Calibration>(bias.error());
    auto gain = matrixAt(b, "gain", "gyro", file);
    if (!gain) return unexpectedOf<Calibration>(gain.error());
    if (std::abs(gain->determinant()) < 1e-12) return fail("gyro.gain: the matrix is singular", file);
    GyroCalibration g{*bias, *gain, std::nullopt, textField(b)};
    if (b.contains("g_sensitivity")) {
      auto gs = matrixAt(b, "g_sensitivity", "gyro", file);
      if (!gs) return unexpectedOf<Calibration>(gs.error());
      g.gSensitivity = *gs;
    }
    c.gyro = g;
  }
  if (j.contains("mag")) {
    const nlohmann::ordered_json& b = j["mag"];
    auto hard = vectorAt(b, "hard_iron", "mag", file);
    if (!hard) return unexpectedOf<Calibration>(hard.error());
    auto soft = matrixAt(b, "soft_iron", "mag", file);
    if (!soft) return unexpectedOf<Calibration>(soft.error());
    if (std::abs(soft->determinant()) < 1e-12) return fail("mag.soft_iron: the matrix is singular", file);
    auto field = numberAt(b, "field_uT", "mag", file);
    if (!field) return unexpectedOf<Calibration>(field.error());
    c.mag = MagCalibration{*hard, *soft, *field, b.value("residual_uT", 0.0), textField(b)};
  }
  return c;
}

}  // namespace

Result<Calibration> parseCalibrationJson(const std::string& text, const std::string& file) {
  auto parsed = parseJson(text, file);
  if (!parsed) return unexpectedOf<Calibration>(parsed.error());
  try {
    return calibrationFromJson(*parsed, file);
  } catch (const nlohmann::json::exception& e) {
    // A field of another type than its key's (found by the fuzzer: a number as the device's name).
    std::string message = e.what();
    const std::size_t bracket = message.find("] ");
    if (bracket != std::string::npos) message = message.substr(bracket + 2);
    return fail("not a valid calibration file: " + message, file);
  }
}

Result<Calibration> readCalibrationJson(const std::string& path) {
  auto text = readTextFile(path);
  if (!text) return unexpectedOf<Calibration>(text.error());
  return parseCalibrationJson(*text, path);
}

Result<void> updateCalibrationFile(const std::string& path, const std::string& blockName,
                                   const nlohmann::ordered_json& block, const std::string& device) {
  nlohmann::ordered_json file = {{"format", "passo-calibration"}, {"version", 1}, {"device", device}, {"created", ""}};
  if (std::filesystem::exists(path)) {
    auto text = readTextFile(path);
    if (!text) return tl::unexpected(text.error());
    auto valid = parseCalibrationJson(*text, path);  // refuse to extend a broken file
    if (!valid) return tl::unexpected(valid.error());
    file = nlohmann::ordered_json::parse(*text);
    if (!device.empty() && file.value("device", "").empty()) file["device"] = device;
  }
  file[blockName] = block;
  file["created"] = isoTimestampNow();
  return writeFileAtomically(path, file.dump(2) + "\n");
}

}  // namespace passo
