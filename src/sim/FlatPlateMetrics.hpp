#pragma once
// Skin friction of a flat plate (NASA TMR's zero-pressure-gradient plate,
// ../shared/reference/nasa_tmr_flatplate.json): the local coefficient at a
// station and the plate's drag coefficient.

#include "core/Communicator.hpp"
#include "flow/PimpleSolver.hpp"

namespace oversea {

/// C_f = τ_w / (½ ρ U²) at the wall face of patch `patch` whose centre is
/// nearest x = `station` (the plate along +x): τ_w/ρ = ν u_t/Δn, u_t the
/// owner cell's velocity along the wall and Δn its centre's distance from
/// the face. Collective.
Real skin_friction_at(const PimpleSolver& solver, Index patch, Real station, Real nu, Real speed,
                      const Communicator& comm);

/// y+ of the wall cell's centre at the face nearest x = `station`: its
/// distance from the face times u_τ = √(τ_w/ρ)/ν, τ_w as skin_friction_at
/// takes it. Collective.
Real wall_y_plus_at(const PimpleSolver& solver, Index patch, Real station, Real nu,
                    const Communicator& comm);

/// C_D = F_x / (½ ρ U² · length · span): the plate's viscous drag over its
/// area (TMR: reference area 2 for a plate of length 2 and unit span).
/// Collective.
Real plate_drag_coefficient(const PimpleSolver& solver, Index patch, Real density, Real speed,
                            Real length, Real span);

}  // namespace oversea
