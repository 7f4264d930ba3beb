#pragma once
// Options of the incompressible pressure–velocity solver, read from the case's
// `flow` and `solver` sections.

#include <string>

#include "fv/Gradient.hpp"
#include "fv/Operators.hpp"

namespace oversea {

/// Numerical options of PIMPLE/SIMPLE.
struct PimpleOptions {
  bool steady = false;  ///< SIMPLE (no time term) or transient PIMPLE
  TimeScheme time_scheme = TimeScheme::bdf2;
  ConvectionScheme convection = ConvectionScheme::linear_upwind;
  GradientScheme gradient = GradientScheme::least_squares;
  int outer_iterations = 3;     ///< per time step (transient)
  int pressure_correctors = 2;  ///< pressure solves per outer iteration
  int non_orthogonal_correctors = 0;
  bool momentum_predictor = true;
  /// SIMPLEC: V/(A + Σ a_N) in the pressure equation instead of V/A; needed
  /// for converging outer iterations when the time term does not dominate.
  bool consistent = false;
  /// Convection with the cell's net outflow taken off its diagonal, u·∇u
  /// rather than ∇·(φu): the same once the fluxes conserve mass, and a
  /// diagonally dominant momentum matrix before they do (an impulsive start
  /// against a wall, cells just uncovered by a moving body).
  bool bounded_convection = true;
  /// Overset: each grid's predicted fringe fluxes are balanced before every
  /// pressure solve (balance_fringe_fluxes), so that the interpolation
  /// between grids puts no net mass into the pressure equation.
  bool overset_mass_correction = false;
  /// Laminar runs: the wall shear (and every fixed-velocity face's viscous
  /// flux) from a one-sided second-order derivative through the next cell
  /// off the wall (add_second_order_wall_flux), in the momentum equations
  /// and in the forces alike. With a turbulence model the walls keep the
  /// two-point difference, on which the wall functions are defined.
  bool second_order_wall_gradient = true;
  Real velocity_relaxation = 1.0;  ///< implicit, on the momentum matrix
  Real pressure_relaxation = 1.0;  ///< explicit, on p after each outer iteration
  Real outer_tolerance = 1e-6;     ///< stop outer iterations when all residuals are below it
  /// A speed above this stops the run as diverged [m/s]; 0 means no limit
  /// (non-finite values always stop it).
  Real velocity_limit = 0;
  /// Velocity components solved; a 2-D case (one cell thick between `empty`
  /// patches) leaves the out-of-plane one at zero, as OpenFOAM does.
  bool solve_component[3] = {true, true, true};
};

/// Physical properties (kinematic: the solver works with p/ρ).
struct FluidProperties {
  Real density = 1.0;               ///< ρ [kg/m³], for forces
  Real kinematic_viscosity = 1e-6;  ///< ν [m²/s]
};

}  // namespace oversea
