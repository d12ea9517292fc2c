<?xml version="1.0"?>
<!-- Postural rest (Sagl et al. 2019): the closers at a low, steady excitation (the paper uses
     0.08 %), gravity acting; the jaw hangs on the passive muscles to a small inter-incisal gap
     (the paper reports 5 mm). Starts from the closed, occluded pose. -->
<scenario version="1" name="rest">
  <description>Postural rest, rigid TMJ, converted anatomical model</description>
  <model file="../build/models/fem_jaw/fem_jaw_rigid.urdf"/>
  <!-- Not yet checked on the FEM-disk model fem_jaw.urdf (issue 4 is open: opening runs there,
       clenching does not yet). -->
  <time duration_s="2.0" step_s="0.001"/>
  <integrator type="backward-euler"/>
  <gravity enabled="true"/>
  <initial_pose settle="false"/>
  <excitations>
    <excitation target="closers">0 0.0008</excitation>
  </excitations>
  <outputs sampling_hz="100"/>
</scenario>
