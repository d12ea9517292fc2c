<?xml version="1.0"?>
<!-- Clenching (Sagl et al. 2019): maximal excitation of the closers (temporalis, masseter and
     medial pterygoid, both sides). The teeth stop the jaw at occlusion; the bite force and the
     TMJ reactions balance the muscles. -->
<scenario version="1" name="clench">
  <description>Maximal clench, default jaw (FEM disks)</description>
  <!-- On the project's own default jaw (models/parametric_jaw, runs on a fresh clone) with its
       FEM TMJ disks between elastic-foundation cartilage layers. `--model
       models/parametric_jaw/parametric_jaw_rigid.urdf` takes the same jaw with a rigid TMJ (seconds
       instead of a minute or two) and, where ../shared is present, `--model
       build/models/fem_jaw/fem_jaw.urdf` the converted anatomical model
       (the whole clench runs there at 1 ms too). -->
  <model file="../models/parametric_jaw/parametric_jaw.urdf"/>
  <time duration_s="0.5" step_s="0.001"/>
  <integrator type="backward-euler"/>
  <gravity enabled="true"/>
  <initial_pose settle="false"/>
  <excitations>
    <excitation target="closers" interpolation="smooth-step">0 0; 0.2 1</excitation>
  </excitations>
  <outputs sampling_hz="200"/>
</scenario>
