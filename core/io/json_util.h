#pragma once

#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "estimation/error.h"

namespace passo {

// Eigen <-> JSON arrays: a vector as [x, y, z], a matrix as rows [[...], [...], [...]].
nlohmann::ordered_json toJson(const Eigen::Vector3d& v);
nlohmann::ordered_json toJson(const Eigen::Matrix3d& m);

// Reads `object[key]` as a 3-vector or a 3x3 matrix; the error names the file and the JSON path.
Result<Eigen::Vector3d> vectorAt(const nlohmann::ordered_json& object, const std::string& key, const std::string& path,
                                 const std::string& file);
Result<Eigen::Matrix3d> matrixAt(const nlohmann::ordered_json& object, const std::string& key, const std::string& path,
                                 const std::string& file);
Result<double> numberAt(const nlohmann::ordered_json& object, const std::string& key, const std::string& path,
                        const std::string& file);

// Parses JSON text; a syntax error names the file, line and column.
Result<nlohmann::ordered_json> parseJson(const std::string& text, const std::string& file);

}  // namespace passo
