<?xml version="1.0"?>
<!-- Clenching (Sagl et al. 2019): maximal excitation of the closers (temporalis, masseter and
     medial pterygoid, both sides). The teeth stop the jaw at occlusion; the bite force and the
     TMJ reactions balance the muscles. -->
<scenario version="1" name="clench">
  <description>Maximal clench, rigid TMJ, converted anatomical model</description>
  <model file="../build/models/fem_jaw/fem_jaw_rigid.urdf"/>
  <!-- On the FEM-disk model fem_jaw.urdf this task does not yet run to its end (issue 4 is
       open: in clenching a tet of the left disk collapses at t = 0.05 s). -->
  <time duration_s="0.5" step_s="0.001"/>
  <integrator type="backward-euler"/>
  <gravity enabled="true"/>
  <initial_pose settle="false"/>
  <excitations>
    <excitation target="closers" interpolation="smooth-step">0 0; 0.2 1</excitation>
  </excitations>
  <outputs sampling_hz="200"/>
</scenario>
