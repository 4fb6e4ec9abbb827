cmake_minimum_required(VERSION 3.22)
project(sphflume VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SPHFLUME_BUILD_CORE "Build the SPH core and the app (OFF builds only wavegen, for library work)" ON)
option(SPHFLUME_BUILD_WAVEGEN "Build the wave-generation library" ON)
option(SPHFLUME_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SPHFLUME_BUILD_BENCH "Build the benchmarks under bench/" ON)
# On by default: the README builds where it runs, and the pair loop gains about 17% (FMA, wider registers;
# docs/validation/performance.md). OFF for a binary that must run on other x86-64 CPUs.
# Off by default: a run in one process needs no MPI. On, `mpirun -np N` shares a run among N processes in
# slabs along the flume (docs/parallel.md); Debian's OpenMPI: apt-get install libopenmpi-dev openmpi-bin.
option(SPHFLUME_MPI "Build the MPI slab decomposition (needs OpenMPI)" OFF)
option(SPHFLUME_NATIVE "Tune for this CPU (-march=native)" ON)
set(SPHFLUME_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Reference data (../shared/data); tests that need it are skipped where it is absent")

# A missing dependency names the Debian package that provides it.
macro(sphflume_require pkg debian)
  find_package(${pkg} ${ARGN} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "sphflume needs ${pkg}: install the Debian package '${debian}' (apt-get install ${debian})")
  endif()
endmacro()

sphflume_require(Eigen3 libeigen3-dev NO_MODULE)
sphflume_require(SUNDIALS libsundials-dev)
sphflume_require(OpenMP g++)  # with g++, OpenMP (libgomp) comes with the compiler
find_package(PkgConfig QUIET)
if(NOT PkgConfig_FOUND)
  message(FATAL_ERROR "sphflume needs pkg-config: install the Debian package 'pkg-config'")
endif()
pkg_check_modules(FFTW3 QUIET IMPORTED_TARGET fftw3)
if(NOT FFTW3_FOUND)
  message(FATAL_ERROR "sphflume needs FFTW3: install the Debian package 'libfftw3-dev'")
endif()
if(SPHFLUME_BUILD_CORE)
  sphflume_require(HDF5 libhdf5-dev COMPONENTS C)
  sphflume_require(tomlplusplus libtomlplusplus-dev)
  sphflume_require(CLI11 libcli11-dev)
  sphflume_require(nlohmann_json nlohmann-json3-dev)
  if(SPHFLUME_MPI)
    sphflume_require(MPI libopenmpi-dev COMPONENTS CXX)
  endif()
endif()

set(SPHFLUME_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)
if(SPHFLUME_NATIVE)
  add_compile_options(-march=native)
endif()

# AddressSanitizer and UndefinedBehaviorSanitizer over the whole tree (CI builds the unit tier and the quick
# integration tests so, .ci/run): any report stops the test that made it. -O1 keeps the tests quick.
option(SPHFLUME_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer targets (fuzz/, docs/fuzzing.md): clang only; the whole tree gets the fuzzer's coverage
# instrumentation and both sanitizers.
option(SPHFLUME_FUZZ "Build the libFuzzer targets under fuzz/ (needs clang)" OFF)
if(SPHFLUME_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SPHFLUME_FUZZ needs clang (apt-get install clang; cmake -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang)")
endif()
if(SPHFLUME_SANITIZE OR SPHFLUME_FUZZ)
  set(sphflume_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${sphflume_sanitizers} -O1 -g1)
  add_link_options(${sphflume_sanitizers})
endif()
if(SPHFLUME_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(SPHFLUME_BUILD_WAVEGEN)
  add_subdirectory(wavegen)
endif()
if(SPHFLUME_BUILD_CORE)
  add_subdirectory(src)
  add_subdirectory(coupling)
  add_subdirectory(src/app)
  include(cmake/layers.cmake)
endif()

if(SPHFLUME_BUILD_TESTS)
  sphflume_require(GTest libgtest-dev)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPHFLUME_BUILD_CORE AND SPHFLUME_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SPHFLUME_BUILD_CORE)
  add_subdirectory(fuzz)
endif()
