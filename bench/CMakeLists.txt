# Google Benchmark programs (JUMPSIM_BUILD_BENCH=ON) and the work-precision table.
find_package(benchmark REQUIRED)

foreach(name bench_dynamics bench_jump bench_csv)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE jumpsim_io benchmark::benchmark_main jumpsim_warnings)
  target_compile_definitions(${name} PRIVATE JUMPSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()

# Not a Google Benchmark: runs every integrator over a tolerance ladder, writes a CSV.
add_executable(work_precision work_precision.cpp)
target_link_libraries(work_precision PRIVATE jumpsim_io jumpsim_warnings)
target_compile_definitions(work_precision PRIVATE JUMPSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
