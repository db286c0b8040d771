// passo-imu-sim: a simulated IMU on a pseudo-terminal, speaking the protocols of interfaces.md.
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "estimation/version.h"

int main(int argc, char** argv) {
  CLI::App app{"Passo's simulated IMU: streams a protocol on a pseudo-terminal", "passo-imu-sim"};
  app.set_version_flag("--version", std::string("passo-imu-sim ") + std::string(passo::programVersion()));
  std::string protocol = "imuline";
  double rate = 200;
  std::string replay;
  app.add_option("--protocol", protocol, "imuline, xbus or ximu3")->check(CLI::IsMember({"imuline", "xbus", "ximu3"}));
  app.add_option("--rate", rate, "Samples per second")->check(CLI::PositiveNumber);
  app.add_option("--replay", replay, "Stream this recording (.csv) instead of the simulator");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "passo-imu-sim: " << e.what() << '\n';
    return 2;
  }
  std::cerr << "passo-imu-sim: streaming is not implemented yet\n";
  return 2;
}
