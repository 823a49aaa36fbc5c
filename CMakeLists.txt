cmake_minimum_required(VERSION 3.25)
project(smoothbench VERSION 0.1.0 LANGUAGES CXX)

# smoothbench: a benchmarking harness for smooth UAV path planning (Cao et al., Mathematics 2025).
# Static libraries whose links point downward only (bench/README.md, "Code layout"):
#   smoothbench_solvers    solvers/        geometry, path, problem, solver interface, composite method
#   smoothbench_baselines  baselines/      the compared methods; public header builtin_solvers.hpp
#   smoothbench_io         bench/io        files, hashes, JSON and path text forms
#   smoothbench_measure    bench/measure   the harness's metrics of a path
#   smoothbench_scenario   bench/scenario  scenario files, corpus, generated families
#   smoothbench_external   bench/external  solvers that are executables (manifest, JSON Lines)
#   smoothbench_results    bench/results   result rows, their schema, CSV/JSON, compare, merge
#   smoothbench_export     bench/export    OMPL benchmark log and database (Planner Arena)
#   smoothbench_tables     bench/tables    table definitions (data/tables)
#   smoothbench_claims     bench/claims    the paper's claims as data (data/claims.json)
#   smoothbench_run        bench/run       the runner: work list, quality pass, timing pass
#   smoothbench_report     bench/report    report.md, table CSVs, SVG figures
#   smoothbench_cli        bench/cli       the subcommands (the executable is bench/cli/main.cpp)
# Executables: smoothbench (bench/cli), smoothbench_microbench (bench/microbench), tests; the
# Python module smoothbench (bench/python, pybind11) when SMOOTHBENCH_PYTHON is on.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SMOOTHBENCH_WERROR "Treat warnings as errors" OFF)
option(SMOOTHBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SMOOTHBENCH_BUILD_MICROBENCHMARKS "Build the Google Benchmark microbenchmarks" ON)
option(SMOOTHBENCH_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
if(SMOOTHBENCH_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SMOOTHBENCH_BUILD_FUZZERS needs clang++ (libFuzzer); the compiler is "
                        "${CMAKE_CXX_COMPILER_ID}: use the `sanitize` preset")
  endif()
  # Coverage feedback for libFuzzer in every library the targets reach (the tests of the same
  # build carry the counters too; they cost little next to the sanitizers).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The Python module (bench/python): on by default when pybind11 and Python's headers are found,
# except in sanitizer builds (an instrumented module does not load into an uninstrumented
# python3). The interpreter is the system's python3 (Debian's, which imports python3-numpy,
# -pandas and -pytest), not one earlier on PATH such as pyenv's; -DPython_EXECUTABLE=... picks
# another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
set(smoothbench_python_default OFF)
if(pybind11_FOUND AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(smoothbench_python_default ON)
endif()
option(SMOOTHBENCH_PYTHON "Build the Python module smoothbench (bench/python, pybind11)"
       ${smoothbench_python_default})
if(SMOOTHBENCH_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "SMOOTHBENCH_PYTHON needs pybind11 and Python 3's headers (Debian: "
                        "pybind11-dev python3-dev; bash .ci/install-deps installs them), or "
                        "-DSMOOTHBENCH_PYTHON=OFF")
  endif()
  # Every static library is linked into the module, a shared object. Without semantic
  # interposition the position-independent code inlines and calls as the executables' does.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

add_library(smoothbench_warnings INTERFACE)
target_compile_options(smoothbench_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(SMOOTHBENCH_WERROR)
  target_compile_options(smoothbench_warnings INTERFACE -Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Header-only: boost::container::small_vector (solvers/path.hpp) and, in the tests,
# Boost.Multiprecision.
find_package(Boost 1.74 REQUIRED CONFIG)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 QUIET CONFIG)
# `export --format ompl-db` (bench/export): Debian's libsqlite3-dev, CMake's FindSQLite3 module.
find_package(SQLite3 REQUIRED)
# NLopt ships a C config (NLopt::nlopt) and a C++ one (NLopt::nlopt_cxx); we want the C++ one.
find_package(nlopt_cxx CONFIG QUIET)
if(TARGET NLopt::nlopt_cxx)
  set(SMOOTHBENCH_NLOPT_TARGET NLopt::nlopt_cxx)
else()
  find_package(NLopt REQUIRED)
  set(SMOOTHBENCH_NLOPT_TARGET NLopt::nlopt)
endif()
# Ipopt 3.11 (Debian 12) has no CMake config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# OMPL defines variables only. Its OMPL_LIBRARIES names Boost .so files that need extra -dev
# packages, so link libompl.so directly (see docs in README, "Dependencies").
find_package(ompl CONFIG REQUIRED)
find_library(SMOOTHBENCH_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIR} REQUIRED)
add_library(smoothbench_ompl INTERFACE)
target_include_directories(smoothbench_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(smoothbench_ompl INTERFACE ${SMOOTHBENCH_OMPL_LIBRARY} Eigen3::Eigen)

# Layering is enforced by include roots: a library's headers are reachable only through a symlink
# to its folder in the build tree, added to the include path of the library and of whatever links
# it. A target therefore sees exactly the headers of the libraries it links (transitively), and an
# upward include (bench/measure including bench/report, bench/ including baselines/...) does not
# compile.
set(SMOOTHBENCH_INCLUDE_ROOTS ${CMAKE_BINARY_DIR}/include)

# smoothbench_expose(<target> <PUBLIC|PRIVATE|INTERFACE> <path> [<root name>]): makes
# <source dir>/<path> (a folder or one header) includable as "<path>" by <target> (and, when
# PUBLIC/INTERFACE, by what links it).
function(smoothbench_expose target scope path)
  set(root_name ${target})
  if(ARGC GREATER 3)
    set(root_name ${ARGV3})
  endif()
  set(root ${SMOOTHBENCH_INCLUDE_ROOTS}/${root_name})
  get_filename_component(parent ${root}/${path} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT EXISTS ${root}/${path})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${path} ${root}/${path} SYMBOLIC)
  endif()
  target_include_directories(${target} ${scope} ${root})
endfunction()

# smoothbench_library(<target> <folder> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
function(smoothbench_library target folder)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${target} STATIC ${ARG_SOURCES})
  smoothbench_expose(${target} PUBLIC ${folder})
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS}
                        smoothbench_warnings)
endfunction()

# Build facts compiled into the tools (version, build type, compiler, source tree).
configure_file(bench/build_info.hpp.in ${SMOOTHBENCH_INCLUDE_ROOTS}/smoothbench_build_info/bench/build_info.hpp
               @ONLY)
add_library(smoothbench_build_info INTERFACE)
target_include_directories(smoothbench_build_info INTERFACE
  ${SMOOTHBENCH_INCLUDE_ROOTS}/smoothbench_build_info)

add_subdirectory(solvers)
add_subdirectory(baselines)
add_subdirectory(bench)

if(SMOOTHBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
