#include "io/summary_csv.h"

#include <array>
#include <string_view>

#include "io/number_text.h"

namespace passo {

namespace {

using Json = nlohmann::ordered_json;

// The summary's statistics and which of their fields become columns.
constexpr std::array<std::string_view, 6> kStatistics{"stride_length_m", "stride_time_s", "speed_mps",
                                                      "stance_pct",      "swing_pct",     "incline_pct"};
constexpr std::array<std::string_view, 3> kStatisticFields{"mean", "sd", "cv_pct"};
constexpr std::array<std::string_view, 4> kScalars{"strides", "strides_found", "distance_m", "duration_s"};
// The left / right comparisons (gait_symmetry.h), each as its left and right means and the symmetry index.
constexpr std::array<std::string_view, 6> kCompared{"stride_length_m", "stride_time_s", "speed_mps",
                                                    "stance_pct",      "step_time_s",   "double_support_pct"};

// "stride_length_m" -> "stride_length": an index has no unit.
std::string_view withoutUnit(std::string_view key) {
  return key.substr(0, key.rfind('_'));
}

const Json& symmetryItem(const Json& symmetry, std::string_view parameter) {
  static const Json kNull;
  if (!symmetry.is_array()) return kNull;
  for (const Json& item : symmetry) {
    if (!item.is_object()) continue;
    const auto name = item.find("parameter");
    if (name != item.end() && name->is_string() && name->get_ref<const std::string&>() == parameter) return item;
  }
  return kNull;
}

// Every cell but the first starts with its comma, so that an empty first cell still counts.
void appendCell(std::string& out, const Json& value, bool first = false) {
  if (!first) out += ',';
  if (value.is_number_integer()) {
    out += std::to_string(value.get<long long>());
  } else if (value.is_number()) {
    appendNumber(out, value.get<double>());
  }  // null or absent: an empty cell
}

const Json& member(const Json& object, std::string_view key) {
  static const Json kNull;
  if (!object.is_object()) return kNull;
  const auto it = object.find(std::string(key));
  return it == object.end() ? kNull : *it;
}

}  // namespace

std::string summaryCsvHeader() {
  std::string out;
  for (std::string_view s : kScalars) {
    if (!out.empty()) out += ',';
    out += s;
  }
  out += ",cadence_strides_per_min";
  for (std::string_view s : kStatistics) {
    for (std::string_view f : kStatisticFields) {
      // "stride_length_m_mean", "stride_length_cv_pct": the unit belongs to mean and sd only.
      out += ',';
      if (f == "cv_pct") {
        out += withoutUnit(s);
        out += "_cv_pct";
      } else {
        out += s;
        out += '_';
        out += f;
      }
    }
  }
  out += ",altitude_change_m";
  // Added after the first columns, so that a reader of the earlier layout still finds them in place.
  out += ",cadence_steps_per_min";
  for (std::string_view c : kCompared) {
    for (std::string_view side : {"_left", "_right"}) {
      out += ',';
      out += c;
      out += side;
    }
    out += ',';
    out += withoutUnit(c);
    out += "_si_pct";
  }
  return out;
}

std::string summaryCsvCells(const Json& summary, const Json& symmetry) {
  std::string out;
  bool first = true;
  for (std::string_view s : kScalars) {
    appendCell(out, member(summary, s), first);
    first = false;
  }
  appendCell(out, member(summary, "cadence_strides_per_min"));
  for (std::string_view s : kStatistics) {
    for (std::string_view f : kStatisticFields) appendCell(out, member(member(summary, s), f));
  }
  appendCell(out, member(summary, "altitude_change_m"));
  appendCell(out, member(summary, "cadence_steps_per_min"));
  for (std::string_view c : kCompared) {
    const Json& item = symmetryItem(symmetry, c);
    for (std::string_view field : {"left", "right", "index_pct"}) appendCell(out, member(item, field));
  }
  return out;
}

std::string csvText(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out + "\"";
}

}  // namespace passo
