<?xml version="1.0"?>
<!-- Clenching (Sagl et al. 2019): maximal excitation of the closers (temporalis, masseter and
     medial pterygoid, both sides). The teeth stop the jaw at occlusion; the bite force and the
     TMJ reactions balance the muscles. -->
<scenario version="1" name="clench">
  <description>Maximal clench, default jaw (rigid TMJ)</description>
  <!-- On the project's own default jaw (models/parametric_jaw, runs on a fresh clone) with a
       rigid TMJ. The FEM-disk models: `--model models/parametric_jaw/parametric_jaw.urdf` (its
       disks carry the whole rest only: the opening fails at t = 0.28 s, models/README.md) and, where
       ../shared is present, the converted anatomical `--model build/models/fem_jaw/fem_jaw.urdf`
       (clenching does not yet run to its end there: the disks are squeezed out of the joints,
       docs/fem-jaw-conversion.md). -->
  <model file="../models/parametric_jaw/parametric_jaw_rigid.urdf"/>
  <time duration_s="0.5" step_s="0.001"/>
  <integrator type="backward-euler"/>
  <gravity enabled="true"/>
  <initial_pose settle="false"/>
  <excitations>
    <excitation target="closers" interpolation="smooth-step">0 0; 0.2 1</excitation>
  </excitations>
  <outputs sampling_hz="200"/>
</scenario>
