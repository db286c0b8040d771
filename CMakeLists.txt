cmake_minimum_required(VERSION 3.25)

# C is enabled because VTK's MPI target needs it (platform-notes.md).
project(passo VERSION 0.1.0 DESCRIPTION "Clinical gait assessment with body-worn IMUs" LANGUAGES C CXX)

# The algorithm version tags every analysis result, so a stored result can be recomputed and compared.
set(PASSO_ALGORITHM_VERSION "0.4.10")

option(PASSO_BUILD_GUI "Build the Qt GUI (passo, passo_ui) and the device layer" ON)
option(PASSO_BUILD_TESTS "Build the test suite" ON)
option(PASSO_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(PASSO_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
option(PASSO_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Release Debug RelWithDebInfo)

find_program(PASSO_CCACHE ccache)
if(PASSO_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER "${PASSO_CCACHE}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${PASSO_CCACHE}")
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(PassoOptions)   # the passo_options INTERFACE target: standard, warnings, definitions
include(PassoLayering)  # passo_assert_no_qt(): the layering rule, checked at configure time

# Real recordings shared with the project live beside the checkout (../shared/data).
set(PASSO_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Public test recordings")

if(PASSO_BUILD_GUI)
  # Found once here: Qt's imported targets are directory-scoped and needed by every layer above io.
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts OpenGL OpenGLWidgets SerialPort Pdf PdfWidgets
                                           Test LinguistTools)
endif()

add_subdirectory(core)
if(PASSO_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
add_subdirectory(resources)

if(PASSO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PASSO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PASSO_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

passo_assert_no_qt(passo_core)
passo_assert_no_qt(passo_io)

message(STATUS "")
message(STATUS "Passo ${PROJECT_VERSION} (algorithm ${PASSO_ALGORITHM_VERSION})")
message(STATUS "  build type        ${CMAKE_BUILD_TYPE}")
message(STATUS "  generator         ${CMAKE_GENERATOR}")
message(STATUS "  ccache            ${PASSO_CCACHE}")
message(STATUS "  GUI               ${PASSO_BUILD_GUI}")
message(STATUS "  tests             ${PASSO_BUILD_TESTS}")
message(STATUS "  benchmarks        ${PASSO_BUILD_BENCH}")
message(STATUS "  fuzz targets      ${PASSO_BUILD_FUZZ}")
message(STATUS "  shared test data  ${PASSO_SHARED_DATA_DIR}")
message(STATUS "")

include(PassoPackaging)  # install rules and CPack (DEB here; NSIS/WiX and DragNDrop elsewhere)
