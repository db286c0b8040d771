# Thin executables: argument parsing and wiring only.
find_package(CLI11 REQUIRED)

add_subdirectory(passo-cli)
add_subdirectory(passo-imu-sim)
if(PASSO_BUILD_GUI)
  add_subdirectory(passo)
endif()
