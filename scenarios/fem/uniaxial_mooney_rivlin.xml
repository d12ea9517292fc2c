<?xml version="1.0" encoding="UTF-8"?>
<!-- Verification: uniaxial tension of an uncoupled Mooney-Rivlin block to a stretch of 1.5.
     C1 = 1 Pa, C2 = 0.5 Pa, kappa = 1000 Pa with U = kappa/2 (ln J)^2. The lateral faces are
     free; three symmetry planes remove the rigid motions without restraining the lateral
     contraction, so the deformation is homogeneous and every element carries the closed-form
     stress sigma_zz = 4.21034 Pa (lateral-free condition solved exactly). The reaction on
     "top" is sigma_zz times the deformed cross-section. -->
<fem_problem name="uniaxial_mooney_rivlin">
  <mesh length_unit="m">
    <box lower="0 0 0" upper="1 1 1" divisions="2 2 2"/>
  </mesh>
  <material type="mooney-rivlin" c1="1" c2="0.5" kappa="1000" volumetric_law="logarithmic"/>
  <node_sets>
    <node_set name="bottom"><plane normal="0 0 1" offset="0"/></node_set>
    <node_set name="top"><plane normal="0 0 1" offset="1"/></node_set>
    <node_set name="symmetry_x"><plane normal="1 0 0" offset="0"/></node_set>
    <node_set name="symmetry_y"><plane normal="0 1 0" offset="0"/></node_set>
  </node_sets>
  <boundary>
    <fixed node_set="bottom" dofs="z"/>
    <fixed node_set="symmetry_x" dofs="x"/>
    <fixed node_set="symmetry_y" dofs="y"/>
    <prescribed node_set="top" dof="z" displacement="0.5"/>
  </boundary>
  <static steps="5">
    <newton max_iterations="30" force_tolerance="1e-10"/>
  </static>
  <output every="1"/>
</fem_problem>
