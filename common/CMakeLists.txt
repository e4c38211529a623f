# runout::common: rheology, case files, metrics, output. Knows no particles and no cells.
file(GLOB_RECURSE common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(runout_common STATIC ${common_sources})
add_library(runout::common ALIAS runout_common)
add_dependencies(runout_common runout_version)
target_include_directories(runout_common PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(runout_common
  PUBLIC GSL::gsl OpenMP::OpenMP_CXX
  PRIVATE tomlplusplus::tomlplusplus hdf5::hdf5 hdf5::hdf5_cpp)
target_compile_options(runout_common PRIVATE ${RUNOUT_WARNINGS})
