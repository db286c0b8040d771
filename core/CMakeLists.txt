find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# tl::expected (libexpected-dev) and fast_float (libfast-float-dev) are header-only; Debian ships no
# CMake package for them, so find the headers.
find_path(PASSO_TL_EXPECTED_INCLUDE tl/expected.hpp REQUIRED)
find_path(PASSO_FAST_FLOAT_INCLUDE fast_float/fast_float.h REQUIRED)

add_subdirectory(estimation)
add_subdirectory(io)
if(PASSO_BUILD_GUI)
  add_subdirectory(device)
endif()
