#pragma once
/// @file
/// Simbody's own error-controlled integrators for the rigid jaw (the coupled backward-Euler
/// stepper of the FEM disks lives beside this in plugin/integrate/ when it lands).

#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

namespace jawsim::plugin::integrate {

/// The integrator names a scenario may give, in the order `jawsim run --help` lists them:
/// "rk-merson" (RungeKuttaMerson, 4th/5th order, the default), "rk3", "rk-feldberg",
/// "cpodes" (implicit BDF, for stiff runs), "verlet", "semi-explicit-euler2".
const std::vector<std::string>& simbodyIntegratorNames();

/// Creates the named integrator on `system`, with relative accuracy `accuracy` and steps no
/// longer than `max_step_s`. Throws std::invalid_argument for an unknown name.
std::unique_ptr<SimTK::Integrator> makeSimbodyIntegrator(const SimTK::System& system,
                                                         const std::string& name, double accuracy,
                                                         double max_step_s);

}  // namespace jawsim::plugin::integrate
