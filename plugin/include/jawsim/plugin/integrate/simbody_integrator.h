#pragma once
/// @file
/// Simbody's own error-controlled integrators for the rigid jaw (the coupled backward-Euler
/// stepper of the FEM disks lives beside this in plugin/integrate/ when it lands).

#include <memory>
#include <string>

#include <Simbody.h>

namespace jawsim::plugin::integrate {

/// Creates the named Simbody integrator on `system` — "rk-merson" (RungeKuttaMerson, 4th/5th
/// order, error controlled) or "cpodes" (implicit BDF with Newton, for stiff runs), the two a
/// scenario may name besides jawsim's backward Euler — with relative accuracy `accuracy` and
/// steps no longer than `max_step_s`. Throws std::invalid_argument for any other name.
std::unique_ptr<SimTK::Integrator> makeSimbodyIntegrator(const SimTK::System& system,
                                                         const std::string& name, double accuracy,
                                                         double max_step_s);

}  // namespace jawsim::plugin::integrate
