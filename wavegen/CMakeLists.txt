# wavegen: wave theory, spectra, paddle motion (SUNDIALS CVODE), spectral analysis (FFTW).
# Knows nothing of particles; the SPH core consumes its PaddleState as a boundary motion.
add_library(wavegen STATIC
  src/dispersion.cpp
  src/transfer_function.cpp
  src/regular_wave.cpp
  src/stokes_third_order.cpp
  src/spectrum.cpp
  src/irregular_wave.cpp
  src/ramp.cpp
  src/wavemaker.cpp
  src/validate.cpp
  src/awas.cpp
  src/paddle_ode.cpp
  src/spectral_analysis.cpp
  src/record_statistics.cpp
  src/target_elevation.cpp
  src/harmonic_analysis.cpp
  src/fourier.cpp
  src/measured_motion.cpp
  src/record_inversion.cpp
  src/record_comparison.cpp
  src/bound_waves.cpp
  src/closed_loop.cpp
  src/periodic_record.cpp
  src/reflection_analysis.cpp
  src/shoaling.cpp)
add_library(sphflume::wavegen ALIAS wavegen)
target_include_directories(wavegen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(wavegen PUBLIC cxx_std_20)
target_compile_options(wavegen PRIVATE ${SPHFLUME_WARNINGS})
# The cvode library of SUNDIALS 6 also carries the dense matrix/solver and the
# fixed-point solver objects; the separate targets are named for clarity.
target_link_libraries(wavegen
  PUBLIC  SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
  PRIVATE SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunnonlinsolfixedpoint_shared PkgConfig::FFTW3 Eigen3::Eigen)
set_target_properties(wavegen PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(SPHFLUME_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 warns falsely from inside its own AVX-512 headers when Eigen's least squares are vectorised for
  # them (the _mm512_undefined_* operands)
  set_source_files_properties(src/harmonic_analysis.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
