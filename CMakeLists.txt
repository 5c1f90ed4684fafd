cmake_minimum_required(VERSION 3.20)
project(jumpsim VERSION 0.2.0 LANGUAGES CXX)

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
# Precompiled headers (issue 22, CI from a clean clone): the heavy library headers parsed once a
# target, not once a file. Off by default under a compiler launcher: ccache cannot cache a file
# compiled against a precompiled header (without extra sloppiness settings), so it would miss.
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(JUMPSIM_PCH_DEFAULT OFF)
else()
  set(JUMPSIM_PCH_DEFAULT ON)
endif()
option(JUMPSIM_PCH "Precompiled headers for the heavy library headers" ${JUMPSIM_PCH_DEFAULT})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Boost 1.74 REQUIRED CONFIG)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt REQUIRED)

# The Python module (src/python: `import jumpsim`), on by default where pybind11 is found. It is
# built for Debian's interpreter, /usr/bin/python3 (the one that sees python3-numpy), unless
# -DPython3_EXECUTABLE names another: an interpreter first on PATH (pyenv) would not see numpy.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
if(pybind11_FOUND)
  set(JUMPSIM_PYTHON_DEFAULT ON)
else()
  set(JUMPSIM_PYTHON_DEFAULT OFF)
  message(STATUS "jumpsim: the Python module is off: pybind11 (pybind11-dev) or the Python 3 "
                 "headers (python3-dev) not found; scripts/deps.sh installs them")
endif()
option(JUMPSIM_BUILD_PYTHON "Build the Python module (needs pybind11 and Python 3 headers)"
       ${JUMPSIM_PYTHON_DEFAULT})
if(JUMPSIM_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "JUMPSIM_BUILD_PYTHON needs pybind11 (pybind11-dev) and python3-dev")
  endif()
  # The layers' static libraries go into the extension module, a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# Warnings for the project's own targets only.
add_library(jumpsim_warnings INTERFACE)
target_compile_options(jumpsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
# The layers are static libraries, linked into the executable and the Python module, never
# interposed: without this, the position-independent code the module needs keeps GCC from inlining
# the layers' own exported functions within a file (-1.1 % instructions a sweep point; outputs
# unchanged, docs/performance.md).
add_compile_options(-fno-semantic-interposition)
if(JUMPSIM_WERROR)
  target_compile_options(jumpsim_warnings INTERFACE -Werror)
endif()

# Link-time optimisation of the hot layers (GCC): physics and sim carry their GIMPLE beside their
# ordinary code (-ffat-lto-objects), and GCC's linker plugin optimises the two as one unit in every
# link that takes them in (the executable, the test binary, the Python module: the plugin does so
# whenever the objects carry GIMPLE), inlining across their files: −2.6 % instructions a sweep
# point, outputs byte-identical (docs/performance.md; no -ffast-math, no -march: the same IEEE
# operations, only fewer calls). The ordinary code serves a link without the plugin. Off for the
# sanitizer build and other compilers.
option(JUMPSIM_LTO "Link-time optimisation of the hot layers, physics and sim (GCC)" ON)
if(JUMPSIM_LTO AND (NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU" OR JUMPSIM_SANITIZE))
  set(JUMPSIM_LTO OFF)
endif()
add_library(jumpsim_lto INTERFACE)  # the compile flags of a layer that takes part
if(JUMPSIM_LTO)
  target_compile_options(jumpsim_lto INTERFACE -flto=auto -ffat-lto-objects)
endif()
if(JUMPSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  # GCC 12's -Wmaybe-uninitialized misfires on libstdc++'s own <regex> and <functional> under the
  # sanitizers' instrumentation (std::function moves inside _NFA); the Release build keeps it.
  target_compile_options(jumpsim_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

include(GNUInstallDirs)  # CMAKE_INSTALL_BINDIR, CMAKE_INSTALL_DATADIR for the install rules
# The layers, lowest first; each is a folder of src/ and a library whose include path is its own
# folder and those of the layers below it, so a lower layer cannot include a higher one.
add_subdirectory(src)
if(JUMPSIM_BUILD_PYTHON)
  add_subdirectory(src/python)
endif()

if(JUMPSIM_PCH)
  include(cmake/precompiled_headers.cmake)
endif()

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

# `cmake --install build [--prefix P] --component jumpsim`: the binary in P/bin, and under
# P/share/jumpsim what it and its users need beside it: the plotting scripts (run --plot finds
# them at BIN/../share/jumpsim/scripts), the bundled configs and the Python package
# (src/python/CMakeLists.txt; PYTHONPATH=P/share/jumpsim/python). The component python puts the
# package in the site folder instead (scripts/setup.sh).
install(TARGETS jumpsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT jumpsim)
install(PROGRAMS scripts/plot_run.py scripts/plot_sweep.py scripts/plot_forward_sweep.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/jumpsim/scripts COMPONENT jumpsim)
install(FILES scripts/jumpsim_plotlib.py DESTINATION ${CMAKE_INSTALL_DATADIR}/jumpsim/scripts
        COMPONENT jumpsim)
install(DIRECTORY scripts/jumpsim_plot DESTINATION ${CMAKE_INSTALL_DATADIR}/jumpsim/scripts
        COMPONENT jumpsim PATTERN __pycache__ EXCLUDE)
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/jumpsim/configs
        COMPONENT jumpsim FILES_MATCHING PATTERN "*.yaml")
