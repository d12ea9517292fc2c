<?xml version="1.0"?>
<!-- Maximum opening (Sagl et al. 2019, "maximum jaw opening"; the lineage's JawDemo):
     bilateral maximal excitation of the openers - lateral pterygoids (inferior and superior
     heads), anterior digastrics, geniohyoids and mylohyoids - rising as the lineage's
     input_activation.txt (a smooth step from 0 at 0 s to 1 at 0.5 s), then held for 0.25 s
     so that the jaw (and, with FEM disks, the disks) settle at maximum opening.
     The converted lineage model already has its hyoid shifted by (0, +7, -7) mm, as the paper's
     opening task requires. -->
<scenario version="1" name="open">
  <description>Maximum opening, default jaw (FEM disks)</description>
  <!-- On the project's own default jaw (models/parametric_jaw, runs on a fresh clone) with its
       FEM TMJ disks between elastic-foundation cartilage layers. `--model
       models/parametric_jaw/parametric_jaw_rigid.urdf` takes the same jaw with a rigid TMJ (seconds
       instead of a minute or two) and, where ../shared is present, `--model
       build/models/fem_jaw/fem_jaw.urdf` the converted anatomical model
       (the whole opening runs there at 1 ms too). -->
  <model file="../models/parametric_jaw/parametric_jaw.urdf"/>
  <time duration_s="0.75" step_s="0.001"/>
  <integrator type="backward-euler"/>
  <gravity enabled="true"/>
  <initial_pose settle="false"/>
  <excitations>
    <excitation target="openers" interpolation="smooth-step">0 0; 0.5 1</excitation>
  </excitations>
  <outputs sampling_hz="200"/>
</scenario>
