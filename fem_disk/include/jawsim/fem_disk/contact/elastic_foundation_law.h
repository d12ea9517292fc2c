#pragma once
/// @file
/// The elastic-foundation (EF) pressure law of articular cartilage, with its clamp short of the
/// full layer thickness, its Servin-style compliance and the lineage's contact damping.
///
/// Sources:
///  - Y. Bei, B. J. Fregly (2004), "Multibody dynamic simulation of knee contact mechanics",
///    Med. Eng. Phys. 26(9):777–789: the nonlinear EF law p(d) = −K ln(1 − d/h),
///    K = (1−ν)E / ((1+ν)(1−2ν)) for a thin layer of thickness h bonded to a rigid substrate.
///  - M. Servin, C. Lacoursière, N. Melin (2006), "Interactive simulation of elastic deformable
///    materials", SIGRAD 2006: regularised (compliant) constraints whose compliance is the
///    inverse of the local stiffness of the potential, c = 1/(∂f/∂d).
///  - B. Sagl, M. Schmid-Schwap, E. Piehslinger, M. Kundi, I. Stavness (2019), Front. Physiol.
///    10:1156: the TMJ model that uses both (h = 0.4 mm, E = 2.7 MPa, ν = 0.49), and its
///    ArtiSynth code (ElasticFoundationForceBehavior, damping 175 kg/s per contact).
/// See docs/contact.md for the derivations and the unit conversion of the damping.
///
/// SI units throughout: d and h in m, E, K and p in Pa, A in m², forces in N.

#include <string>

namespace jawsim::fem {

/// Parameters of an EF cartilage layer. All SI.
struct ElasticFoundationParameters {
  double youngs_modulus_pa = 2.7e6;  ///< E of the layer [Pa] (Sagl et al. 2019: 2.7 MPa)
  double poissons_ratio = 0.49;      ///< ν of the layer [-] (Sagl et al. 2019: 0.49)
  double thickness_m = 0.4e-3;       ///< h, the layer thickness [m] (paper 0.4 mm; lineage code 0.45 mm)
  /// Contact damping D [N·s/m = kg/s] per contact node: the damping force on a penetrating node
  /// is −D ḋ along the contact normal, ḋ its penetration rate [m/s] (ArtiSynth's compliant
  /// contact, f = −K d − D ḋ per contact point). It is NOT a pressure per rate. The lineage's
  /// 175 is in kg/s = mN/(mm/s), which is the same unit as N/(m/s): 175 kg/s = 175 N·s/m in SI.
  double damping_n_s_per_m = 175.0;
  /// ε of the clamp: the log law holds for d ≤ d_c = (1 − ε) h and is continued linearly (C¹)
  /// beyond it. 0 < ε < 1. With ε = 0.01, p(d_c) = K ln 100 ≈ 4.6 K (≈ 213 MPa for the TMJ
  /// parameters, some 20–100× any physiological joint pressure) and the slope there is 100× the
  /// small-strain slope K/h, so a physical solution never reaches the clamp while a Newton iterate
  /// that overshoots sees a finite, consistent force and stiffness.
  double clamp_epsilon = 0.01;
};

/// Checks the parameters: E > 0, −1 < ν < 0.5, h > 0, D ≥ 0, 0 < ε < 1, all finite.
/// @param where names the source of the parameters in the message (e.g. "layer 'cartilage_mandible_left'").
/// @throws InputError naming the parameter, its value and the fix.
void validateElasticFoundationParameters(const ElasticFoundationParameters& parameters,
                                         const std::string& where = "elastic foundation");

/// K = (1−ν)E / ((1+ν)(1−2ν)) [Pa], the foundation modulus of Bei & Fregly (2004) (the
/// constrained, or P-wave, modulus of the layer material). Validates E and ν (InputError).
double calcFoundationModulus(double youngs_modulus_pa, double poissons_ratio);

/// The response of the law at one penetration, for a node carrying area A. What an implicit
/// stepper needs (it mirrors ArtiSynth's computeResponse: force, compliance, damping).
struct ElasticFoundationResponse {
  double pressure_pa = 0;            ///< p(d) [Pa] (0 for d ≤ 0)
  double slope_pa_per_m = 0;         ///< dp/dd [Pa/m] (0 for d < 0; K/h at d = 0⁺)
  double force_n = 0;                ///< A p(d) [N], along the contact normal
  double stiffness_n_per_m = 0;      ///< A dp/dd [N/m] = ∂(force)/∂d
  /// c = 1/(A dp/dd) [m/N], the compliance of the regularised constraint (Servin et al. 2006);
  /// +∞ where the node does not penetrate (no constraint). Finite for every d > 0 thanks to the clamp.
  double compliance_m_per_n = 0;
  bool clamped = false;              ///< d > d_c: the linear continuation was used
};

/// The EF law of one layer (immutable after construction; copyable).
///
///  p(d) = 0                                 d ≤ 0 (no contact)
///  p(d) = −K ln(1 − d/h)                    0 < d ≤ d_c = (1 − ε) h
///  p(d) = K ln(1/ε) + K/(εh) (d − d_c)      d > d_c (C¹ linear continuation)
///  dp/dd = K/(h − d) on the log branch, K/(εh) beyond d_c.
/// p is C⁰ at d = 0 (p(0) = 0) with a slope jump 0 → K/h, as every unilateral contact.
class ElasticFoundationLaw {
 public:
  /// @throws InputError for invalid parameters (see validateElasticFoundationParameters).
  explicit ElasticFoundationLaw(const ElasticFoundationParameters& parameters,
                                const std::string& where = "elastic foundation");

  /// p(d) [Pa] for a penetration d [m] (any real d; d ≤ 0 gives 0).
  double calcPressure(double penetration_m) const;
  /// dp/dd [Pa/m]; 0 for d ≤ 0 (the one-sided value at d = 0 is taken from the no-contact side).
  double calcPressureSlope(double penetration_m) const;
  /// Pressure, slope, force, stiffness and compliance at d for a node of area A [m²] (A ≥ 0).
  ElasticFoundationResponse calcResponse(double penetration_m, double area_m2) const;
  /// The strain energy per unit area stored in the layer at penetration d, ∫₀ᵈ p [J/m²], whose
  /// derivative is p (useful for energy checks and line searches).
  double calcEnergyDensity(double penetration_m) const;

  const ElasticFoundationParameters& getParameters() const { return parameters_; }
  double getFoundationModulus() const { return modulus_; }       ///< K [Pa]
  double getThickness() const { return parameters_.thickness_m; }  ///< h [m]
  double getClampPenetration() const { return clamp_penetration_; }  ///< d_c = (1 − ε)h [m]
  double getDamping() const { return parameters_.damping_n_s_per_m; }  ///< D [N·s/m] per node

 private:
  ElasticFoundationParameters parameters_;
  double modulus_ = 0;              // K
  double clamp_penetration_ = 0;    // d_c
  double clamp_pressure_ = 0;       // p(d_c) = K ln(1/ε)
  double clamp_slope_ = 0;          // K/(ε h)
};

}  // namespace jawsim::fem
