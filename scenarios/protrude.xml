<?xml version="1.0"?>
<!-- Incisal edge-to-edge protrusion (Sagl et al. 2019): both lateral pterygoids (inferior and
     superior heads) at maximum, with a low co-activation of the closers and the jaw-opening
     suprahyoids for stability. -->
<scenario version="1" name="protrude">
  <description>Protrusion, default jaw (FEM disks)</description>
  <!-- On the project's own default jaw (models/parametric_jaw, runs on a fresh clone) with its
       FEM TMJ disks between elastic-foundation cartilage layers. `--model
       models/parametric_jaw/parametric_jaw_rigid.urdf` takes the same jaw with a rigid TMJ (seconds
       instead of a minute or two) and, where ../shared is present, `--model
       build/models/fem_jaw/fem_jaw.urdf` the converted anatomical model
       (the whole protrusion runs there at 1 ms too). -->
  <model file="../models/parametric_jaw/parametric_jaw.urdf"/>
  <time duration_s="0.75" step_s="0.001"/>
  <integrator type="backward-euler"/>
  <gravity enabled="true"/>
  <initial_pose settle="false"/>
  <excitations>
    <excitation target="bi_lp" interpolation="smooth-step">0 0; 0.3 1</excitation>
    <excitation target="closers" interpolation="smooth-step">0 0; 0.3 0.05</excitation>
    <excitation target="bi_hopen" interpolation="smooth-step">0 0; 0.3 0.05</excitation>
  </excitations>
  <outputs sampling_hz="200"/>
</scenario>
