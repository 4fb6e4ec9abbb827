sphflume_add_gtest(wavegen_tests
  SOURCES
    dispersion_test.cpp
    transfer_function_test.cpp
    regular_wave_test.cpp
    stokes_third_order_test.cpp
    spectrum_test.cpp
    irregular_wave_test.cpp
    ramp_test.cpp
    wavemaker_test.cpp
    validate_test.cpp
    awas_test.cpp
    paddle_ode_test.cpp
    spectral_analysis_test.cpp
    record_statistics_test.cpp
    target_elevation_test.cpp
    harmonic_analysis_test.cpp
    fourier_test.cpp
    measured_motion_test.cpp
    record_inversion_test.cpp
    record_comparison_test.cpp
    bound_waves_test.cpp
    closed_loop_test.cpp
    periodic_record_test.cpp
    reflection_analysis_test.cpp
    shoaling_test.cpp
  LIBS wavegen)
gtest_discover_tests(wavegen_tests PROPERTIES LABELS unit)
