# runout: ISPH and Savage–Hutter models of dry granular collapses sharing one rheology.
cmake_minimum_required(VERSION 3.25)
project(runout VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# sqrt without the errno check: the same values (doc/decisions/0033-inner-loops-same-values-fewer-cycles.md)
add_compile_options(-fno-math-errno)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# -DRUNOUT_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++: only the case loader's fuzz target (tests/fuzz/).
option(RUNOUT_FUZZ "build only the case loader's libFuzzer target (clang)" OFF)
if(RUNOUT_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)          # SUNDIALS' config needs OpenMP findable too
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS arkode nvecserial)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)   # FindHDF5: the serial build (never pkg-config hdf5)
find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(GTest REQUIRED)

add_compile_definitions(EIGEN_MPL2_ONLY)
set(RUNOUT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# Git revision, written at configure time and refreshed by a target only when it changes.
add_custom_target(runout_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DBINARY_DIR=${CMAKE_BINARY_DIR}
          -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/common/version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/runout/version.hpp)

add_subdirectory(common)
add_subdirectory(savage_hutter)
add_subdirectory(sph)
add_subdirectory(cases)
add_subdirectory(benchmarks)

enable_testing()
include(GoogleTest)
add_subdirectory(tests)
