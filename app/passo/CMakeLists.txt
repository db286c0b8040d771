add_executable(passo main.cpp)
set_target_properties(passo PROPERTIES AUTOMOC ON)
target_link_libraries(passo PRIVATE passo_ui passo_options)
# Where the GUI finds the bundled demo session before it is installed.
target_compile_definitions(passo PRIVATE PASSO_SOURCE_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
install(TARGETS passo RUNTIME DESTINATION bin)
