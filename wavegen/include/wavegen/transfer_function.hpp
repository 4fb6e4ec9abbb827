#pragma once
// First-order wavemaker transfer functions: wave height over paddle stroke.

namespace sphflume::wavegen {

// Piston H/S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd) (Biesel & Suquet 1951); -> kd shallow, -> 2 deep.
double piston_height_to_stroke(double kd);
// Flap hinged at the bed, S the stroke at the still water level:
// H/S = 4 sinh kd (kd sinh kd - cosh kd + 1) / (kd (sinh 2kd + 2kd)) (Biesel & Suquet 1951); -> kd/2, -> 2.
double flap_height_to_stroke(double kd);

}  // namespace sphflume::wavegen
