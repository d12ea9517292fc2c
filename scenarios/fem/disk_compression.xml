<?xml version="1.0" encoding="UTF-8"?>
<!-- Demo: a TMJ-disk-like specimen, 10 x 10 x 2 mm, with the disk material of Sagl et al. 2019
     (Mooney-Rivlin C1 = 9e5 Pa, C2 = 9e2 Pa, kappa = 9e7 Pa; nodal-averaged pressure against
     volumetric locking) compressed by 15 % (0.3 mm) between two bonded rigid plates in ten
     load steps. The reaction on "lower_plate" balances the force on "upper_plate". -->
<fem_problem name="disk_compression">
  <mesh length_unit="mm">
    <box lower="0 0 0" upper="10 10 2" divisions="10 10 4"/>
  </mesh>
  <material type="mooney-rivlin" c1="9e5" c2="9e2" kappa="9e7" volumetric_law="quadratic"
            density="1000" formulation="nodal"/>
  <node_sets>
    <node_set name="lower_plate"><plane normal="0 0 1" offset="0" tolerance="1e-6"/></node_set>
    <node_set name="upper_plate"><plane normal="0 0 1" offset="2" tolerance="1e-6"/></node_set>
  </node_sets>
  <load_curves>
    <load_curve name="press" interpolation="linear">
      <point time="0" value="0"/>
      <point time="1" value="1"/>
    </load_curve>
  </load_curves>
  <boundary>
    <fixed node_set="lower_plate" dofs="xyz"/>
    <fixed node_set="upper_plate" dofs="xy"/>
    <prescribed node_set="upper_plate" dof="z" displacement="-0.3" curve="press"/>
  </boundary>
  <static steps="10">
    <newton max_iterations="25" force_tolerance="1e-8" displacement_tolerance="1e-10"/>
  </static>
  <output every="1"/>
</fem_problem>
