add_executable(passo-cli main.cpp analyze_command.cpp calibrate_command.cpp simulate_command.cpp commands.h)
target_link_libraries(passo-cli PRIVATE passo_io passo_core CLI11::CLI11 passo_options)
install(TARGETS passo-cli RUNTIME DESTINATION bin)
