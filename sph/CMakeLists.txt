# runout::sph: the incompressible SPH model (Liang & He 2014). Links runout::common only,
# never runout::sh.
file(GLOB_RECURSE sph_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(runout_sph STATIC ${sph_sources})
add_library(runout::sph ALIAS runout_sph)
target_include_directories(runout_sph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(runout_sph PUBLIC runout::common Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_options(runout_sph PRIVATE ${RUNOUT_WARNINGS})
