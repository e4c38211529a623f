# runout_benchmark: speed figures of both models (benchmarks/README.md); never part of the tests.
# Its default case files are those of this source tree (RUNOUT_SOURCE_DIR).
add_executable(runout_benchmark runout_benchmark.cpp benchmark_support.cpp under_load.cpp
  size_scaling.cpp)
target_link_libraries(runout_benchmark PRIVATE runout_cli CLI11::CLI11 OpenMP::OpenMP_CXX)
target_compile_definitions(runout_benchmark PRIVATE RUNOUT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_options(runout_benchmark PRIVATE ${RUNOUT_WARNINGS})
