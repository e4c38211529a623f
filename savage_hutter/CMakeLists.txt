# runout::sh: the Savage–Hutter depth-averaged model, time integration by SUNDIALS ARKODE.
# Links runout::common only, never runout::sph.
file(GLOB_RECURSE sh_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(runout_sh STATIC ${sh_sources})
add_library(runout::sh ALIAS runout_sh)
target_include_directories(runout_sh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(runout_sh PUBLIC runout::common PRIVATE SUNDIALS::arkode SUNDIALS::nvecserial)
target_compile_options(runout_sh PRIVATE ${RUNOUT_WARNINGS})
