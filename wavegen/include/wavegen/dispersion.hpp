#pragma once
// Linear (Airy) dispersion relation and the speeds derived from it.

namespace sphflume::wavegen {

inline constexpr double default_gravity = 9.81;
inline constexpr double pi = 3.14159265358979323846;

// Wavenumber k [rad/m] solving omega^2 = g k tanh(k d) (Airy 1845); Newton from the
// explicit start of Guo (2002); relative residual < 1e-12 for k d in [1e-3, 50] (tested).
double wavenumber(double omega, double depth, double g = default_gravity);
// Angular frequency omega = sqrt(g k tanh(k d)) (Airy 1845).
double angular_frequency(double k, double depth, double g = default_gravity);
// Relative residual |omega^2 - g k tanh(kd)| / omega^2 of the dispersion relation.
double dispersion_residual(double omega, double k, double depth, double g = default_gravity);
// Wavelength L = 2 pi / k for period T (Airy 1845).
double wavelength(double period, double depth, double g = default_gravity);
// Phase speed c = omega / k (Airy 1845).
double phase_speed(double period, double depth, double g = default_gravity);
// Group velocity ratio n = cg / c = (1 + 2kd / sinh 2kd) / 2 (Rayleigh 1877).
double group_velocity_ratio(double kd);
// Group speed cg = n c (Rayleigh 1877).
double group_speed(double period, double depth, double g = default_gravity);

}  // namespace sphflume::wavegen
