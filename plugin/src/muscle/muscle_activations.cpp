#include "jawsim/plugin/muscle/muscle_activations.h"

#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/muscle/activation_dynamics.h"

namespace jawsim::plugin::muscle {
namespace internal {

using SimTK::Stage;
using SimTK::State;
using SimTK::Value;

class MuscleActivationsImpl : public SimTK::Force::Custom::Implementation {
 public:
  // The element reaches its subsystem's state through the subsystem's index rather than a
  // reference to the GeneralForceSubsystem handle, which the caller may destroy (the System
  // owns the subsystem itself). State::allocateZ(index, …) is Subsystem::allocateZ.
  MuscleActivationsImpl(SimTK::SubsystemIndex forces, std::vector<std::string> names,
                        std::vector<double> activation_times_s,
                        std::vector<double> deactivation_times_s,
                        std::shared_ptr<const ExcitationSource> excitations,
                        std::vector<double> initial_activations)
      : forces_(forces),
        names_(std::move(names)),
        activation_times_s_(std::move(activation_times_s)),
        deactivation_times_s_(std::move(deactivation_times_s)),
        excitations_(std::move(excitations)),
        initial_activations_(std::move(initial_activations)) {}

  int getNumMuscles() const { return static_cast<int>(names_.size()); }

  void calcForce(const State&, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override {}
  SimTK::Real calcPotentialEnergy(const State&) const override { return 0; }

  void realizeTopology(State& state) const override {
    const int n = getNumMuscles();
    first_z_ = state.allocateZ(forces_, SimTK::Vector(n, initial_activations_.data()));
    frozen_ = state.allocateDiscreteVariable(forces_, Stage::Instance, new Value<bool>(false));
    excitation_cache_ = state.allocateCacheEntry(
        forces_, Stage::Time, new Value<std::vector<double>>(std::vector<double>(n, 0.0)));
  }

  void realizeTime(const State& state) const override {
    std::vector<double>& u = Value<std::vector<double>>::updDowncast(
                                 state.updCacheEntry(forces_, excitation_cache_))
                                 .upd();
    excitations_->calcExcitations(state.getTime(), &u);
    JAWSIM_ASSERT(static_cast<int>(u.size()) == getNumMuscles());
    for (int i = 0; i < getNumMuscles(); ++i) {
      if (!std::isfinite(u[i])) {
        std::ostringstream problem;
        problem << "the excitation at t = " << state.getTime() << " s is " << u[i];
        throw fem::InputError("muscle '" + names_[i] + "'", problem.str(),
                              "give the muscle a finite excitation in the scenario");
      }
      u[i] = clampExcitation(u[i]);
    }
  }

  void realizeAcceleration(const State& state) const override {
    SimTK::Vector& zdot = state.updZDot(forces_);
    const SimTK::Vector& z = state.getZ(forces_);
    const bool frozen = isFrozen(state);
    const std::vector<double>& u = getExcitations(state);
    for (int i = 0; i < getNumMuscles(); ++i) {
      const int k = static_cast<int>(first_z_) + i;
      zdot[k] = frozen ? 0.0
                       : calcActivationRate(u[i], z[k], activation_times_s_[i],
                                            deactivation_times_s_[i]);
    }
  }

  double getActivation(const State& state, int muscle) const {
    return state.getZ(forces_)[zIndex(muscle)];
  }
  void setActivation(State& state, int muscle, double activation) const {
    state.updZ(forces_)[zIndex(muscle)] = activation;
  }
  double getExcitation(const State& state, int muscle) const {
    return getExcitations(state)[checkedMuscle(muscle)];
  }
  double getActivationRate(const State& state, int muscle) const {
    return state.getZDot(forces_)[zIndex(muscle)];
  }
  void setFrozen(State& state, bool frozen) const {
    Value<bool>::updDowncast(state.updDiscreteVariable(forces_, frozen_)).upd() = frozen;
  }
  bool isFrozen(const State& state) const {
    return Value<bool>::downcast(state.getDiscreteVariable(forces_, frozen_)).get();
  }
  int getSystemZIndex(const State& state, int muscle) const {
    return static_cast<int>(state.getZStart(forces_)) + zIndex(muscle);
  }

 private:
  int checkedMuscle(int muscle) const {
    JAWSIM_ASSERT(muscle >= 0 && muscle < getNumMuscles());
    return muscle;
  }
  int zIndex(int muscle) const { return static_cast<int>(first_z_) + checkedMuscle(muscle); }
  const std::vector<double>& getExcitations(const State& state) const {
    return Value<std::vector<double>>::downcast(state.getCacheEntry(forces_, excitation_cache_))
        .get();
  }

  SimTK::SubsystemIndex forces_;
  std::vector<std::string> names_;
  std::vector<double> activation_times_s_;
  std::vector<double> deactivation_times_s_;
  std::shared_ptr<const ExcitationSource> excitations_;
  std::vector<double> initial_activations_;
  // Topology "cache": filled in realizeTopology, constant afterwards (Simbody's convention).
  mutable SimTK::ZIndex first_z_;
  mutable SimTK::DiscreteVariableIndex frozen_;
  mutable SimTK::CacheEntryIndex excitation_cache_;
};

namespace {

MuscleActivationsImpl* makeImpl(SimTK::GeneralForceSubsystem& forces,
                                const std::vector<model::Muscle>& muscles,
                                std::shared_ptr<const ExcitationSource> excitations,
                                const std::vector<double>& initial_activations) {
  JAWSIM_THROW_UNLESS(forces.isInSystem(), "MuscleActivations",
                      "the GeneralForceSubsystem belongs to no MultibodySystem",
                      "construct it with the MultibodySystem first");
  JAWSIM_THROW_UNLESS(excitations != nullptr, "MuscleActivations", "no excitation source",
                      "pass an ExcitationSource");
  const std::size_t n = muscles.size();
  JAWSIM_THROW_UNLESS(initial_activations.empty() || initial_activations.size() == n,
                      "MuscleActivations",
                      std::to_string(initial_activations.size()) + " initial activations for " +
                          std::to_string(n) + " muscles",
                      "give one initial activation per muscle, or none");
  std::vector<std::string> names;
  std::vector<double> tau_act, tau_deact;
  std::vector<double> initial = initial_activations.empty() ? std::vector<double>(n, 0.0)
                                                            : initial_activations;
  for (std::size_t i = 0; i < n; ++i) {
    const model::Muscle& m = muscles[i];
    const std::string where = "muscle '" + m.name + "'";
    JAWSIM_THROW_UNLESS(std::isfinite(m.activation_time_s) && m.activation_time_s > 0, where,
                        "activation_time_s = " + std::to_string(m.activation_time_s) +
                            " is not > 0",
                        "give a positive activation time constant");
    JAWSIM_THROW_UNLESS(std::isfinite(m.deactivation_time_s) && m.deactivation_time_s > 0, where,
                        "deactivation_time_s = " + std::to_string(m.deactivation_time_s) +
                            " is not > 0",
                        "give a positive deactivation time constant");
    JAWSIM_THROW_UNLESS(initial[i] >= 0 && initial[i] <= 1, where,
                        "initial activation " + std::to_string(initial[i]) + " is outside [0, 1]",
                        "give an initial activation in [0, 1]");
    names.push_back(m.name);
    tau_act.push_back(m.activation_time_s);
    tau_deact.push_back(m.deactivation_time_s);
  }
  return new MuscleActivationsImpl(forces.getMySubsystemIndex(), std::move(names),
                                   std::move(tau_act), std::move(tau_deact),
                                   std::move(excitations), std::move(initial));
}

}  // namespace
}  // namespace internal

MuscleActivations::MuscleActivations(SimTK::GeneralForceSubsystem& forces,
                                     const std::vector<model::Muscle>& muscles,
                                     std::shared_ptr<const ExcitationSource> excitations,
                                     const std::vector<double>& initial_activations)
    : SimTK::Force::Custom(forces, internal::makeImpl(forces, muscles, std::move(excitations),
                                                      initial_activations)) {}

const internal::MuscleActivationsImpl& MuscleActivations::getActivationsImpl() const {
  return dynamic_cast<const internal::MuscleActivationsImpl&>(getImplementation());
}

int MuscleActivations::getNumMuscles() const { return getActivationsImpl().getNumMuscles(); }

double MuscleActivations::getActivation(const SimTK::State& state, int muscle) const {
  return getActivationsImpl().getActivation(state, muscle);
}

void MuscleActivations::setActivation(SimTK::State& state, int muscle, double activation) const {
  getActivationsImpl().setActivation(state, muscle, activation);
}

double MuscleActivations::getExcitation(const SimTK::State& state, int muscle) const {
  return getActivationsImpl().getExcitation(state, muscle);
}

double MuscleActivations::getActivationRate(const SimTK::State& state, int muscle) const {
  return getActivationsImpl().getActivationRate(state, muscle);
}

void MuscleActivations::setFrozen(SimTK::State& state, bool frozen) const {
  getActivationsImpl().setFrozen(state, frozen);
}

bool MuscleActivations::isFrozen(const SimTK::State& state) const {
  return getActivationsImpl().isFrozen(state);
}

int MuscleActivations::getSystemZIndex(const SimTK::State& state, int muscle) const {
  return getActivationsImpl().getSystemZIndex(state, muscle);
}

}  // namespace jawsim::plugin::muscle
