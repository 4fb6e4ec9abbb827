#pragma once
// Active wave absorption at a piston from the elevation measured in front of it.

namespace sphflume::wavegen {

// Correction velocity U_c = -G sqrt(g/d) (eta_measured - eta_target): in linear shallow water the
// paddle then moves with the particle velocity of the wave coming back at it, so that wave is
// not re-reflected (Milgram 1970; Schaffer & Klopman 2000, shallow-water limit).
double shallow_water_absorption_velocity(double eta_measured, double eta_target, double depth, double g,
                                         double gain = 1.0);
// Reflection coefficient the shallow-water absorber leaves for a wave of depth ratio kd:
// R = |r - 1| / (r + 1), r = sqrt(kd tanh kd) / (H/S)_Biesel(kd) the ratio of the true piston
// impedance U/eta to the shallow-water one sqrt(g/d) (impedance mismatch; Schaffer & Klopman 2000).
double awas_shallow_water_reflection(double kd);
// Largest kd for which awas_shallow_water_reflection(kd) <= tolerance (bisection on [1e-4, 10]).
double awas_kd_limit(double tolerance = 0.05);

}  // namespace sphflume::wavegen
