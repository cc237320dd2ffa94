cmake_minimum_required(VERSION 3.25)
project(fapkit VERSION 0.1.0 DESCRIPTION "MPEG-4 facial animation and quadratic deformation tables" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build the fapkit library as a shared library" OFF)
option(FAPKIT_BUILD_TESTS "Build the tests" ON)
option(FAPKIT_BUILD_BENCH "Build the benchmarks" ON)
option(FAPKIT_BUILD_CLI "Build the fapkit command" ON)
option(FAPKIT_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(FAPKIT_BUILD_PYTHON "Build the Python module where Python, numpy and pybind11 are found" ON)
# Debian's layout for modules installed outside the package manager (/usr/local/lib/python3/dist-packages).
set(FAPKIT_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE PATH
  "Where `cmake --install` puts the fapkit Python package, relative to the prefix")
set(FAPKIT_SANITIZE "" CACHE STRING "Sanitizers to enable, e.g. address,undefined")
# The code around the library can be compiled at a lower optimisation than the library it
# exercises, which keeps the build type's: the dev preset compiles the command's thin files and
# the tests at -O0 (half their compile time under the sanitizers), the release preset the tests at
# -O0 too (the shipped command stays at -O3).
set(FAPKIT_CLI_CODE_FLAGS "" CACHE STRING "Extra compile flags for the command's own files, e.g. -O0")
set(FAPKIT_TEST_CODE_FLAGS "" CACHE STRING "Extra compile flags for the tests, e.g. -O1")

# GNU gold (binutils, beside the default linker) links the tests' and the command's executables
# against the static library several times faster than ld.bfd: 8 s against 20 s for the release
# tests on 2 cores.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=gold FAPKIT_HAVE_GOLD)
  if(FAPKIT_HAVE_GOLD)
    add_link_options(-fuse-ld=gold)
  endif()
endif()

if(FAPKIT_SANITIZE)
  add_compile_options(-fsanitize=${FAPKIT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${FAPKIT_SANITIZE})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(pugixml REQUIRED)
find_package(fmt REQUIRED)

include(GNUInstallDirs)
include(cmake/warnings.cmake)

# The library's layers, in the order in which each may use the ones before it (docs/modules.md).
set(FAPKIT_LAYERS core model faces streams conversion landmarks expressions pictures tracking operations)
add_subdirectory(lib)
if(FAPKIT_BUILD_CLI)
  add_subdirectory(converters)
endif()
if(FAPKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FAPKIT_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is not built")
  endif()
endif()
if(FAPKIT_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(FAPKIT_BUILD_PYTHON)
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module NumPy)
  # pybind11's own Python search fails hard where FindPython found none: ask only after it did.
  if(Python_FOUND AND Python_NumPy_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python_FOUND AND Python_NumPy_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "Python with numpy and pybind11 not found: the Python module is not built "
                   "(Debian: python3-dev python3-numpy pybind11-dev)")
  endif()
endif()
