add_executable(passo-imu-sim main.cpp)
target_link_libraries(passo-imu-sim PRIVATE passo_io passo_core CLI11::CLI11 util passo_options)
install(TARGETS passo-imu-sim RUNTIME DESTINATION bin)
