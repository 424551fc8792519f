cmake_minimum_required(VERSION 3.25)
project(propload VERSION 0.1.0 LANGUAGES CXX C)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PROPLOAD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PROPLOAD_WERROR "Treat compiler warnings as errors" ON)
option(PROPLOAD_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(PROPLOAD_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang), every library instrumented" OFF)
option(PROPLOAD_MPI "Build propload generate with MPI and parallel HDF5 (openmpi-bin, libhdf5-openmpi-dev)" OFF)

if(PROPLOAD_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  # Debian installs the parallel HDF5 beside the serial one; its compiler wrapper finds it.
  set(HDF5_PREFER_PARALLEL TRUE)
  find_program(PROPLOAD_H5PCC NAMES h5pcc h5pcc.openmpi REQUIRED)
  set(HDF5_C_COMPILER_EXECUTABLE ${PROPLOAD_H5PCC} CACHE FILEPATH "HDF5 compiler wrapper" FORCE)
endif()

add_library(propload_warnings INTERFACE)
target_compile_options(propload_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict> $<$<BOOL:${PROPLOAD_WERROR}>:-Werror>)

if(PROPLOAD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(PROPLOAD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PROPLOAD_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(runtime)
add_subdirectory(generator)
add_subdirectory(bench)
add_subdirectory(python)

if(PROPLOAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PROPLOAD_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
