<?xml version="1.0" encoding="UTF-8"?>
<!-- Example: a 100 x 10 x 10 mm neo-Hookean cantilever, clamped at x = 0, with a 0.01 N tip load
     shared by the nodes of the free end. Euler-Bernoulli: w = F L^3 / (3 E I) = 4 mm for
     E = 1 MPa (the coarse linear-tet mesh is stiffer than that). -->
<fem_problem name="cantilever">
  <mesh length_unit="mm">
    <box lower="0 0 0" upper="100 10 10" divisions="20 2 2"/>
  </mesh>
  <material type="neo-hookean" E="1e6" nu="0.3" density="1100"/>
  <node_sets>
    <node_set name="clamp"><plane normal="1 0 0" offset="0"/></node_set>
    <node_set name="tip"><plane normal="1 0 0" offset="100"/></node_set>
  </node_sets>
  <boundary>
    <fixed node_set="clamp" dofs="xyz"/>
  </boundary>
  <loads>
    <nodal_force node_set="tip" force="0 0 -0.01" distribution="total"/>
  </loads>
  <static steps="4"/>
</fem_problem>
