#include "jawsim/plugin/integrate/simbody_integrator.h"

#include <stdexcept>

namespace jawsim::plugin::integrate {

std::unique_ptr<SimTK::Integrator> makeSimbodyIntegrator(const SimTK::System& system,
                                                         const std::string& name, double accuracy,
                                                         double max_step_s) {
  std::unique_ptr<SimTK::Integrator> integrator;
  if (name == "rk-merson") {
    integrator = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
  } else if (name == "cpodes") {
    integrator = std::make_unique<SimTK::CPodesIntegrator>(system, SimTK::CPodes::BDF,
                                                           SimTK::CPodes::Newton);
  } else {
    throw std::invalid_argument("unknown integrator '" + name + "'");
  }
  integrator->setAccuracy(accuracy);
  integrator->setMaximumStepSize(max_step_s);
  // Joint and cable constraints are projected to this tolerance after every step.
  integrator->setConstraintTolerance(std::min(1e-6, accuracy));
  return integrator;
}

}  // namespace jawsim::plugin::integrate
