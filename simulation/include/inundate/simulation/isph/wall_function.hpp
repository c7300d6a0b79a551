#pragma once
// The log law of the wall, for bed friction on walls and terrain (solver.wall_friction: log_law).

namespace inundate::sim::isph {

// Friction velocity u* = √(τ_w/ρ) of a flow moving at tangential speed u_t (m/s) at distance y (m) from a wall of
// equivalent sand roughness k_s (m; 0 = hydraulically smooth), fluid kinematic viscosity ν (m²/s):
//   u_t/u* = (1/κ) ln(E y⁺ / (1 + C_s k_s⁺)),  y⁺ = y u*/ν, k_s⁺ = k_s u*/ν,  κ = 0.41, E = 9.793, C_s = 0.3,
// or the viscous sublayer u*² = ν u_t/y where that gives more (y⁺ below about 11 on a smooth wall). The
// roughness term is the usual blend between the smooth law and Nikuradse's fully rough
// u_t/u* = (1/κ) ln(y/k_s) + 8.5 (Cebeci & Bradshaw 1977; the form of common CFD wall functions).
double log_law_friction_velocity(double u_t, double y, double nu, double ks);

}  // namespace inundate::sim::isph
