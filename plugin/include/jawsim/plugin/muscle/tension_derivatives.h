#pragma once
/// @file
/// The partial derivatives of a muscle's tension, shared by the muscle laws. The implicit
/// stepper linearises F(l, l̇, a) with them; every value is checked against finite
/// differences in the tests.

namespace jawsim::plugin::muscle {

/// ∂F/∂l, ∂F/∂l̇ and ∂F/∂a of a tension F(a, l, l̇) [N] at one point. Where a law has a kink
/// (the Peck curves' ends), the one-sided derivative of the branch the point lies on is given.
struct TensionDerivatives {
  double dF_dl_N_per_m = 0;        ///< ∂F/∂l, with l the path length [m]
  double dF_dldot_Ns_per_m = 0;    ///< ∂F/∂l̇, with l̇ the lengthening speed [m/s]
  double dF_da_N = 0;              ///< ∂F/∂a, with a the activation [-]
};

}  // namespace jawsim::plugin::muscle
