cmake_minimum_required(VERSION 3.20)
project(jumpsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(JUMPSIM_WERROR "Treat warnings as errors" OFF)
option(JUMPSIM_SANITIZE "Build with ASan+UBSan (first report is fatal)" OFF)
option(JUMPSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(JUMPSIM_BUILD_BENCH "Build the Google Benchmark suite" OFF)
option(JUMPSIM_BUILD_FUZZ "Build the libFuzzer target (needs clang)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Boost 1.74 REQUIRED CONFIG)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt REQUIRED)

# Warnings for the project's own targets only.
add_library(jumpsim_warnings INTERFACE)
target_compile_options(jumpsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(JUMPSIM_WERROR)
  target_compile_options(jumpsim_warnings INTERFACE -Werror)
endif()
if(JUMPSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# Core library: the physics. Knows nothing of files or the command line.
add_library(jumpsim_core
  src/model.cpp
  src/dynamics.cpp
  src/impact.cpp
  src/controller.cpp
  src/phases.cpp
  src/energy.cpp
  src/simulation.cpp
  src/metrics.cpp
  src/sweep.cpp
  src/design_search.cpp
)
# odeint's rosenbrock4 (uBLAS) does not compile as C++20 with Boost 1.74: its own C++17 objects.
add_library(jumpsim_rosenbrock OBJECT src/stepper_rosenbrock.cpp)
set_target_properties(jumpsim_rosenbrock PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)
target_link_libraries(jumpsim_rosenbrock PRIVATE Eigen3::Eigen Boost::headers jumpsim_warnings)
target_sources(jumpsim_core PRIVATE $<TARGET_OBJECTS:jumpsim_rosenbrock>)
target_include_directories(jumpsim_core PUBLIC src)
target_link_libraries(jumpsim_core PUBLIC Eigen3::Eigen Boost::headers PRIVATE NLopt::nlopt jumpsim_warnings)

# I/O library: configuration files and output writers.
add_library(jumpsim_io
  src/config.cpp
  src/csv_writer.cpp
  src/summary_writer.cpp
  src/atomic_file.cpp
  src/results_csv.cpp
)
target_link_libraries(jumpsim_io PUBLIC jumpsim_core yaml-cpp fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE jumpsim_warnings)

# The command-line tool.
add_library(jumpsim_cli STATIC src/cli.cpp src/cli_sweep.cpp)
target_link_libraries(jumpsim_cli PUBLIC jumpsim_io CLI11::CLI11 Threads::Threads PRIVATE jumpsim_warnings)
target_compile_definitions(jumpsim_cli PRIVATE JUMPSIM_VERSION="${PROJECT_VERSION}"
  JUMPSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_executable(jumpsim src/main.cpp)
target_link_libraries(jumpsim PRIVATE jumpsim_cli jumpsim_warnings)

if(JUMPSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(JUMPSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(JUMPSIM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
