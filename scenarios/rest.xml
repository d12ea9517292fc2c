<?xml version="1.0"?>
<!-- Postural rest (Sagl et al. 2019): the closers at a low, steady excitation (the paper uses
     0.08 %), gravity acting; the jaw hangs on the passive muscles to a small inter-incisal gap
     (the paper reports 5 mm). Starts from the closed, occluded pose. -->
<scenario version="1" name="rest">
  <description>Postural rest, default jaw (FEM disks)</description>
  <!-- On the project's own default jaw (models/parametric_jaw, runs on a fresh clone) with its
       FEM TMJ disks between elastic-foundation cartilage layers. `--model
       models/parametric_jaw/parametric_jaw_rigid.urdf` takes the same jaw with a rigid TMJ (seconds
       instead of a minute or two) and, where ../shared is present, `--model
       build/models/fem_jaw/fem_jaw.urdf` the converted anatomical model
       (the whole rest runs there at 1 ms too). -->
  <model file="../models/parametric_jaw/parametric_jaw.urdf"/>
  <time duration_s="2.0" step_s="0.001"/>
  <integrator type="backward-euler"/>
  <gravity enabled="true"/>
  <initial_pose settle="false"/>
  <excitations>
    <excitation target="closers">0 0.0008</excitation>
  </excitations>
  <outputs sampling_hz="100"/>
</scenario>
