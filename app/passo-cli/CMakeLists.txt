add_executable(passo-cli main.cpp)
target_link_libraries(passo-cli PRIVATE passo_io passo_core CLI11::CLI11 passo_options)
install(TARGETS passo-cli RUNTIME DESTINATION bin)
