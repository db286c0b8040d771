#include "io/json_util.h"

#include <algorithm>
#include <cmath>

namespace passo {

nlohmann::ordered_json toJson(const Eigen::Vector3d& v) {
  return nlohmann::ordered_json::array({v.x(), v.y(), v.z()});
}

nlohmann::ordered_json toJson(const Eigen::Matrix3d& m) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}

namespace {

bool isFiniteNumber(const nlohmann::ordered_json& j) {
  return j.is_number() && std::isfinite(j.get<double>());
}

}  // namespace

Result<Eigen::Vector3d> vectorAt(const nlohmann::ordered_json& object, const std::string& key, const std::string& path,
                                 const std::string& file) {
  const std::string where = path.empty() ? key : path + "." + key;
  if (!object.contains(key)) return fail(where + ": missing", file);
  const nlohmann::ordered_json& j = object[key];
  if (!j.is_array() || j.size() != 3 || !std::all_of(j.begin(), j.end(), isFiniteNumber)) {
    return fail(where + ": expected an array of 3 numbers", file);
  }
  return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

Result<Eigen::Matrix3d> matrixAt(const nlohmann::ordered_json& object, const std::string& key, const std::string& path,
                                 const std::string& file) {
  const std::string where = path.empty() ? key : path + "." + key;
  if (!object.contains(key)) return fail(where + ": missing", file);
  const nlohmann::ordered_json& j = object[key];
  const auto isRow = [](const nlohmann::ordered_json& row) {
    return row.is_array() && row.size() == 3 && std::all_of(row.begin(), row.end(), isFiniteNumber);
  };
  if (!j.is_array() || j.size() != 3 || !std::all_of(j.begin(), j.end(), isRow)) {
    return fail(where + ": expected a 3x3 array of numbers (rows)", file);
  }
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = j[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)].get<double>();
  return m;
}

Result<double> numberAt(const nlohmann::ordered_json& object, const std::string& key, const std::string& path,
                        const std::string& file) {
  const std::string where = path.empty() ? key : path + "." + key;
  if (!object.contains(key)) return fail(where + ": missing", file);
  if (!isFiniteNumber(object[key])) return fail(where + ": expected a number", file);
  return object[key].get<double>();
}

Result<nlohmann::ordered_json> parseJson(const std::string& text, const std::string& file) {
  try {
    return nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::ordered_json::parse_error& e) {
    // e.byte is the 1-based position of the failure: turn it into line and column.
    const std::size_t at = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    const auto line =
        static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n')) + 1;
    const std::size_t lineStart = text.rfind('\n', at == 0 ? 0 : at - 1);
    const std::size_t column = lineStart == std::string::npos ? at + 1 : at - lineStart;
    std::string message = e.what();
    const std::size_t colon = message.rfind(": ");
    if (colon != std::string::npos) message = message.substr(colon + 2);
    return fail("invalid JSON: " + message, file, line, column);
  } catch (const nlohmann::json::exception& e) {
    // Not a syntax error but still bad input, e.g. a number beyond double (found by the fuzzer).
    std::string message = e.what();
    const std::size_t bracket = message.find("] ");
    if (bracket != std::string::npos) message = message.substr(bracket + 2);
    return fail("invalid JSON: " + message, file);
  }
}

}  // namespace passo
