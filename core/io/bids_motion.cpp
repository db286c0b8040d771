#include "io/bids_motion.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/number_text.h"
#include "io/text_file.h"

namespace fs = std::filesystem;

namespace passo {

namespace {

bool isLabel(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isalnum(c) != 0; });
}

// "foot_right" -> "RightFoot", as BIDS examples name tracked points.
std::string trackedPointOf(const std::string& placement) {
  const std::size_t underscore = placement.find('_');
  auto capital = [](std::string w) {
    if (!w.empty()) w[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(w[0])));
    return w;
  };
  if (placement.empty()) return "Sensor";
  if (underscore == std::string::npos) return capital(placement);
  return capital(placement.substr(underscore + 1)) + capital(placement.substr(0, underscore));
}

struct Channel {
  std::string name, component, type, units;
};

// The vendor's own orientation quaternion an import kept (vendor_export.h: the extra columns orientation_x,
// _y, _z, _w), as BIDS's ORNT channels quat_x, quat_y, quat_z, quat_w in that order; empty without all four.
std::vector<const ExtraColumn*> vendorQuaternion(const Recording& r) {
  std::vector<const ExtraColumn*> parts;
  for (const char* part : {"orientation_x", "orientation_y", "orientation_z", "orientation_w"}) {
    const auto c = std::find_if(r.extraColumns.begin(), r.extraColumns.end(),
                                [&](const ExtraColumn& e) { return e.name == part && e.values.size() == r.size(); });
    if (c == r.extraColumns.end()) return {};
    parts.push_back(&*c);
  }
  return parts;
}

}  // namespace

Result<std::string> writeBidsMotion(const std::string& root, const BidsNames& n, const Recording& si,
                                    const std::string& sourceFile) {
  if (!isLabel(n.subject)) return fail("BIDS subject label '" + n.subject + "': letters and digits only");
  if (!isLabel(n.task)) return fail("BIDS task label '" + n.task + "': letters and digits only");
  if (!n.session.empty() && !isLabel(n.session)) {
    return fail("BIDS session label '" + n.session + "': letters and digits only");
  }
  if (!isLabel(n.trackingSystem))
    return fail("BIDS tracking system '" + n.trackingSystem + "': letters and digits only");
  if (si.accUnit != Unit::MetresPerSecond2 || si.gyrUnit != Unit::RadiansPerSecond) {
    return fail("the BIDS export needs the recording in SI units (calibrate or convert it first)");
  }
  const std::string point = n.trackedPoint.empty() ? trackedPointOf(si.placement) : n.trackedPoint;
  fs::path folder = fs::path(root) / ("sub-" + n.subject);
  std::string stem = "sub-" + n.subject;
  if (!n.session.empty()) {
    folder /= "ses-" + n.session;
    stem += "_ses-" + n.session;
  }
  folder /= "motion";
  stem += "_task-" + n.task + "_tracksys-" + n.trackingSystem;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return fail("cannot create the folder: " + ec.message(), folder.string());

  std::vector<Channel> channels{{"latency", "n/a", "LATENCY", "s"}};
  for (const char* axis : {"x", "y", "z"}) channels.push_back({point + "_ACC_" + axis, axis, "ACCEL", "m/s^2"});
  for (const char* axis : {"x", "y", "z"}) channels.push_back({point + "_GYR_" + axis, axis, "GYRO", "rad/s"});
  const bool mag = si.hasMag() && si.magUnit == Unit::Microtesla;
  if (mag) {
    for (const char* axis : {"x", "y", "z"}) channels.push_back({point + "_MAG_" + axis, axis, "MAGN", "uT"});
  }
  const std::vector<const ExtraColumn*> quaternion = vendorQuaternion(si);
  for (const char* part : {"quat_x", "quat_y", "quat_z", "quat_w"}) {
    if (!quaternion.empty()) channels.push_back({point + "_ORNT_" + part, part, "ORNT", "n/a"});
  }

  std::string tsv;
  tsv.reserve(si.size() * 100);
  for (std::size_t i = 0; i < si.size(); ++i) {
    appendNumber(tsv, si.time_s[i] - si.time_s.front());
    for (int a = 0; a < 3; ++a) {
      tsv += '\t';
      appendNumber(tsv, si.acc[i][a]);
    }
    for (int a = 0; a < 3; ++a) {
      tsv += '\t';
      appendNumber(tsv, si.gyr[i][a]);
    }
    if (mag) {
      for (int a = 0; a < 3; ++a) {
        tsv += '\t';
        appendNumber(tsv, si.mag[i][a]);
      }
    }
    for (const ExtraColumn* part : quaternion) {
      tsv += '\t';
      appendNumber(tsv, part->values[i]);
    }
    tsv += '\n';
  }
  std::string channelsTsv = "name\tcomponent\ttype\ttracked_point\tunits\tplacement\n";
  for (const Channel& c : channels) {
    channelsTsv += c.name + "\t" + c.component + "\t" + c.type + "\t" + (c.type == "LATENCY" ? "n/a" : point) + "\t" +
                   c.units + "\t" + (si.placement.empty() ? "n/a" : si.placement) + "\n";
  }
  const double rate = si.sampleRateHz();
  nlohmann::ordered_json sidecar = {
      {"TaskName", n.task},
      {"SamplingFrequency", rate},
      {"SamplingFrequencyEffective", si.size() > 1 ? double(si.size() - 1) / si.durationS() : rate},
      {"TrackingSystemName", n.trackingSystem},
      {"MotionChannelCount", channels.size()},
      {"LATENCYChannelCount", 1},
      {"ACCELChannelCount", 3},
      {"GYROChannelCount", 3},
      {"MAGNChannelCount", mag ? 3 : 0},
      {"ORNTChannelCount", quaternion.size()},
      {"RecordingDuration", si.durationS()},
      {"RecordingType", "continuous"},
      {"MissingValues", "n/a"},
      {"SoftwareVersions", "Passo"},
      {"Description", "Exported by Passo from " + fs::path(sourceFile).filename().string() +
                          "; sensor frame, calibrated, specific force (+9.81 m/s^2 up at rest)" +
                          (quaternion.empty() ? "" : "; ORNT: the exporting vendor's own orientation estimate")},
  };
  const fs::path description = fs::path(root) / "dataset_description.json";
  if (!fs::exists(description)) {
    const nlohmann::ordered_json dataset = {
        {"Name", "Passo gait recordings"}, {"BIDSVersion", "1.9.0"}, {"DatasetType", "raw"}};
    if (auto ok = writeFileAtomically(description.string(), dataset.dump(2) + "\n"); !ok)
      return tl::unexpected(ok.error());
  }
  const std::string base = (folder / stem).string();
  if (auto ok = writeFileAtomically(base + "_motion.tsv", tsv); !ok) return tl::unexpected(ok.error());
  if (auto ok = writeFileAtomically(base + "_motion.json", sidecar.dump(2) + "\n"); !ok)
    return tl::unexpected(ok.error());
  if (auto ok = writeFileAtomically(base + "_channels.tsv", channelsTsv); !ok) return tl::unexpected(ok.error());
  return base;
}

}  // namespace passo
