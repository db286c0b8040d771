// passo-imu-sim: a simulated IMU on a pseudo-terminal (openpty), speaking the protocols of
// interfaces.md at a chosen rate, from the simulator or from a recording, with the faults of a real
// link injected on purpose. Prints the terminal's path on the first line of stdout.
#include <CLI/CLI.hpp>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <string>
#include <thread>

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include "estimation/calibration.h"
#include "estimation/simulation_scenarios.h"
#include "estimation/version.h"
#include "io/recording_csv.h"
#include "io/simulated_device.h"

namespace {

using Clock = std::chrono::steady_clock;

passo::Result<std::vector<passo::DeviceSample>> samplesOf(const passo::Recording& si) {
  std::vector<passo::DeviceSample> out(si.size());
  for (std::size_t i = 0; i < si.size(); ++i) {
    out[i].acc = si.acc[i];
    out[i].gyr = si.gyr[i];
    if (si.hasMag()) out[i].mag = si.mag[i];
  }
  if (out.empty()) return passo::fail("no samples to stream");
  return out;
}

// The walking patient or calibration manoeuvre of the simulator, in SI (the unit's true calibration).
passo::Result<std::vector<passo::DeviceSample>> scenarioSamples(const std::string& name, std::uint64_t seed,
                                                                double rate, double& fieldUt) {
  auto session = passo::simulateScenario(name, seed, rate);
  if (!session) return tl::unexpected(session.error());
  fieldUt = session->site.fieldUt;
  const passo::Calibration truth = passo::truthCalibration(session->model, session->site.fieldUt);
  auto si = passo::applyCalibration(session->recording, truth);
  if (!si) return tl::unexpected(si.error());
  return samplesOf(*si);
}

// Writes the frames of `chunk` (each ending at one of `frameEnds`) without ever waiting for a reader, as a
// device's firmware sends whole packets: while the terminal is full (no reader yet, or one far behind) the
// packets due are lost whole, and the reader sees a gap in the packet counter. A packet the terminal took
// in part is finished first when it has room again (`pending`), before any later one: it is never cut in
// two, which would read as a corrupted frame (the fault injection's to make).
void sendWholeFrames(int fd, const std::vector<std::uint8_t>& chunk, const std::vector<std::size_t>& frameEnds,
                     std::vector<std::uint8_t>& pending) {
  auto send = [fd](const std::uint8_t* data, std::size_t size) -> std::size_t {
    const ssize_t n = ::write(fd, data, size);
    return n > 0 ? static_cast<std::size_t>(n) : 0;
  };
  if (fd < 0) return;
  if (!pending.empty()) {
    pending.erase(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(send(pending.data(), pending.size())));
    if (!pending.empty()) return;  // still full: this chunk's packets are lost
  }
  std::size_t off = 0;
  for (const std::size_t end : frameEnds) {
    const std::size_t sent = send(chunk.data() + off, end - off);
    if (sent > 0 && off + sent < end) {
      pending.assign(chunk.begin() + static_cast<std::ptrdiff_t>(off + sent),
                     chunk.begin() + static_cast<std::ptrdiff_t>(end));
      return;
    }
    off = end;  // sent, or lost whole
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Passo's simulated IMU: streams a protocol on a pseudo-terminal", "passo-imu-sim"};
  app.set_version_flag("--version", std::string("passo-imu-sim ") + std::string(passo::programVersion()));
  std::string protocol = "imuline";
  double rate = 200;
  std::string scenario = "walk-100";
  std::string replay;
  std::uint64_t seed = 1;
  double duration = 0;
  double garbage = 0;
  double corrupt = 0;
  double drop = 0;
  double stall = 0;
  double stallAt = 5;
  double disconnectAt = 0;
  std::string dumpSource;
  std::string link;
  double reconnectAfter = 0;
  app.add_option("--protocol", protocol, "imuline, xbus or ximu3")->check(CLI::IsMember({"imuline", "xbus", "ximu3"}));
  app.add_option("--rate", rate, "Samples per second")->check(CLI::Range(1.0, 4000.0));
  app.add_option("--scenario", scenario, "Simulator scenario (passo-cli simulate --help lists them)");
  app.add_option("--replay", replay, "Stream this recording (.csv) instead of the simulator");
  app.add_option("--seed", seed, "Random seed (the sensor unit, the noise and the faults)");
  double speed = 1;
  app.add_option("--speed", speed, "Stream this many times faster than real time (device time is unchanged)")
      ->check(CLI::Range(0.1, 50.0));
  app.add_option("--duration", duration, "Seconds to stream, then exit (0: until killed)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--garbage", garbage, "Probability of random bytes before a frame")->check(CLI::Range(0.0, 1.0));
  app.add_option("--corrupt", corrupt, "Probability of a corrupted frame")->check(CLI::Range(0.0, 1.0));
  app.add_option("--drop", drop, "Probability of a dropped frame")->check(CLI::Range(0.0, 1.0));
  app.add_option("--stall", stall, "Stop sending for this many seconds once (at --stall-at)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--stall-at", stallAt, "When the stall starts, s")->check(CLI::NonNegativeNumber);
  app.add_option("--disconnect-at", disconnectAt, "Close the terminal (unplug) after this many seconds")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--link", link, "Also reach the terminal through this symbolic link (a stable port name)");
  app.add_option("--reconnect-after", reconnectAfter,
                 "With --disconnect-at: plug back in after this many seconds (a new terminal behind --link)")
      ->check(CLI::NonNegativeNumber);
  double startEpoch = 0;
  app.add_option("--start-epoch", startEpoch,
                 "Send sample 0 at this wall-clock time (s since the epoch): two devices walking one walk "
                 "(a thigh and a shank, two feet) start together")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--dump-source", dumpSource,
                 "Write the samples the device would stream (SI, one per seq) to this CSV and exit; for tests");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "passo-imu-sim: " << e.what() << '\n';
    return 2;
  }

  passo::Result<std::vector<passo::DeviceSample>> samples = tl::unexpected(passo::Error{});
  double siteFieldUt = 0;
  if (!replay.empty()) {
    auto rec = passo::readRecordingCsv(replay);
    if (!rec) {
      std::cerr << "passo-imu-sim: " << rec.error().describe() << '\n';
      return 2;
    }
    auto si = passo::toSi(*rec);
    samples = si ? samplesOf(*si) : tl::unexpected(si.error());
  } else {
    samples = scenarioSamples(scenario, seed, rate, siteFieldUt);
  }
  if (!samples) {
    std::cerr << "passo-imu-sim: " << samples.error().describe() << '\n';
    return 2;
  }
  // Xsens reports the field in "au", 1 being the field strength at the factory calibration
  // (interfaces.md): the simulated unit's factory saw the site's field; a replay divides by its own mean.
  if (protocol == "xbus" && samples->front().mag) {
    double strength = 0;
    if (replay.empty()) {
      strength = siteFieldUt;
    } else {
      for (const auto& s : *samples) strength += s.mag->norm();
      strength /= static_cast<double>(samples->size());
    }
    if (strength > 0) {
      for (auto& s : *samples) *s.mag /= strength;
    }
  }

  if (!dumpSource.empty()) {
    passo::Recording out;
    out.headerSampleRateHz = rate;
    if (protocol == "xbus") out.magUnit = passo::Unit::ArbitraryMagnetic;
    bool mag = samples->front().mag.has_value();
    for (std::size_t i = 0; i < samples->size(); ++i) {
      out.time_s.push_back(static_cast<double>(i) / rate);
      out.acc.push_back((*samples)[i].acc);
      out.gyr.push_back((*samples)[i].gyr);
      if (mag) out.mag.push_back((*samples)[i].mag.value_or(Eigen::Vector3d::Zero()));
    }
    if (auto ok = passo::writeRecordingCsv(out, dumpSource); !ok) {
      std::cerr << "passo-imu-sim: " << ok.error().describe() << '\n';
      return 1;
    }
    return 0;
  }

  // A terminal pair for the "device"; raw, so bytes pass untouched.
  int master = -1;
  int slave = -1;
  std::vector<std::uint8_t> pending;  // the rest of a frame the terminal took in part
  auto plugIn = [&]() -> bool {
    char name[256] = {};
    if (::openpty(&master, &slave, name, nullptr, nullptr) != 0) return false;
    termios raw{};
    ::tcgetattr(slave, &raw);
    ::cfmakeraw(&raw);
    ::tcsetattr(slave, TCSANOW, &raw);
    // Non-blocking: like a real device, the simulator never waits for a reader; unread bytes are lost.
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    if (!link.empty()) {
      const std::string temporary = link + ".new";
      ::unlink(temporary.c_str());
      if (::symlink(name, temporary.c_str()) != 0 || ::rename(temporary.c_str(), link.c_str()) != 0) return false;
    }
    std::cout << name << std::endl;
    return true;
  };
  auto unplug = [&] {
    pending.clear();  // the link is gone, and the frame with it
    ::close(master);
    ::close(slave);
    master = slave = -1;
  };
  if (!plugIn()) {
    std::perror("passo-imu-sim: openpty");
    return 1;
  }
  passo::SimulatedDevice device(protocol, std::move(*samples), rate, passo::DeviceFaults{garbage, corrupt, drop, seed});
  if (startEpoch > 0) {  // the terminal is open (its path printed) while the walk waits to start
    const auto at = std::chrono::system_clock::time_point(
        std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double>(startEpoch)));
    std::this_thread::sleep_until(at);
  }
  const auto start = Clock::now();
  // When sample 0 left, on the wall clock: sample k leaves k / rate later (tests of clock alignment).
  std::cout << "start_epoch_s " << std::fixed << std::setprecision(6)
            << std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count() << std::endl;
  double stalled = 0;
  std::vector<std::uint8_t> bytes;
  std::vector<std::uint8_t> chunk;
  std::vector<std::size_t> frameEnds;  // where each frame ends in `chunk`
  bool unplugged = false;
  while (true) {
    const double now = speed * std::chrono::duration<double>(Clock::now() - start).count();
    if (duration > 0 && now >= duration) break;
    if (disconnectAt > 0 && now >= disconnectAt && !unplugged) {
      unplug();  // unplugged: the terminal goes away
      unplugged = true;
      if (reconnectAfter <= 0) break;
      std::this_thread::sleep_for(std::chrono::duration<double>(reconnectAfter));
      if (!plugIn()) break;
    }
    if (stall > 0 && now >= stallAt && stalled == 0) {
      std::this_thread::sleep_for(std::chrono::duration<double>(stall));
      stalled = stall;
    }
    // Send every sample due by now (the device's clock runs through a stall or an unplugging: those
    // samples are lost).
    const auto due = static_cast<std::uint64_t>(now * rate);
    chunk.clear();
    frameEnds.clear();
    while (device.sent() < due) {
      if (device.next(bytes)) {
        chunk.insert(chunk.end(), bytes.begin(), bytes.end());
        frameEnds.push_back(chunk.size());
      }
      if (stalled > 0 && device.sent() < static_cast<std::uint64_t>((stallAt + stall) * rate) &&
          device.sent() > static_cast<std::uint64_t>(stallAt * rate)) {
        chunk.clear();  // samples of the stall never leave the device
        frameEnds.clear();
      }
    }
    sendWholeFrames(master, chunk, frameEnds, pending);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (master >= 0) unplug();
  if (!link.empty()) ::unlink(link.c_str());
  return 0;
}
