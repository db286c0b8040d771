#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace passo {

// The byte frames of interfaces.md's protocols, as a device sends them: what passo-imu-sim streams and
// what the decoders' tests feed. Values in SI (acc m/s^2, gyr rad/s, mag uT; xbus mag in au).
std::string imulineHeader(const std::string& deviceId, double rateHz);
std::string imulineFrame(std::uint32_t seq, std::uint64_t timeUs, const Eigen::Vector3d& acc,
                         const Eigen::Vector3d& gyr, const std::optional<Eigen::Vector3d>& mag);
std::vector<std::uint8_t> xbusFrame(std::uint16_t counter, std::uint32_t sampleTimeFine, const Eigen::Vector3d& acc,
                                    const Eigen::Vector3d& gyr, const std::optional<Eigen::Vector3d>& mag);
// The inertial line, then (with a field) the magnetometer line of the same timestamp.
std::string ximu3Frames(std::uint64_t timeUs, const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr,
                        const std::optional<Eigen::Vector3d>& mag);

}  // namespace passo
