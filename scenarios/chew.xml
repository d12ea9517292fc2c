<?xml version="1.0"?>
<!-- One unilateral chewing cycle on the right (working) side, beyond the paper's four tasks.
     The excitation pattern follows the EMG sequence of human unilateral chewing as the dynamic
     chewing models use it (Hannam et al. 2008, "A dynamic model of jaw and hyoid biomechanics
     during chewing", J Biomech 41:1069-1076; Langenbach and Hannam 1999, Arch Oral Biol
     44:557-573; timing after Moller 1966, Acta Physiol Scand 69 Suppl 280):
       opening   0.00-0.30 s  bilateral jaw openers (digastrics, mylohyoids, geniohyoids) and the
                              inferior lateral pterygoids, the balancing (left) side's stronger, so
                              that the jaw opens and swings to the working side;
       closing   0.25-0.45 s  the openers fall; the working side's temporalis and masseter and the
                              balancing side's medial pterygoid rise (the jaw is pulled up and back
                              to the midline, the working side leading);
       power     0.45-0.62 s  the closers at their chewing level with the working side's superior
                              lateral pterygoid (it steadies the condyle and disk in the power
                              stroke); the teeth meet (no bolus is modelled);
       release   0.62-0.80 s  every muscle relaxes.
     The amplitudes are fractions of maximal excitation chosen within the 10-40 % MVC that the
     closers reach in chewing a soft bolus; the knots are jawsim's, not measured data. -->
<scenario version="1" name="chew">
  <description>One right-side chewing cycle, default jaw (FEM disks)</description>
  <!-- On the project's own default jaw (models/parametric_jaw, runs on a fresh clone) with its
       FEM TMJ disks between elastic-foundation cartilage layers. `--model
       models/parametric_jaw/parametric_jaw_rigid.urdf` takes the same jaw with a rigid TMJ (seconds
       instead of a minute or two) and, where ../shared is present, `--model
       build/models/fem_jaw/fem_jaw.urdf` the converted anatomical model. -->
  <model file="../models/parametric_jaw/parametric_jaw.urdf"/>
  <time duration_s="0.8" step_s="0.001"/>
  <integrator type="backward-euler"/>
  <gravity enabled="true"/>
  <initial_pose settle="false"/>
  <excitations>
    <!-- opening: both sides' hyoid openers, and the lateral pterygoids' inferior heads -->
    <excitation target="bi_hopen" interpolation="smooth-step">0 0; 0.15 0.12; 0.3 0.08; 0.38 0</excitation>
    <excitation target="lip" interpolation="smooth-step">0 0; 0.15 0.2; 0.3 0.12; 0.38 0</excitation>
    <excitation target="rip" interpolation="smooth-step">0 0; 0.15 0.05; 0.3 0.03; 0.38 0</excitation>
    <!-- closing and power stroke: working side's temporalis and masseter, balancing side's
         medial pterygoid, a lower level on the other closers -->
    <excitation target="rt" interpolation="smooth-step">0 0; 0.25 0; 0.45 0.12; 0.55 0.35; 0.62 0.35; 0.75 0</excitation>
    <excitation target="rm" interpolation="smooth-step">0 0; 0.25 0; 0.45 0.1; 0.55 0.35; 0.62 0.35; 0.75 0</excitation>
    <excitation target="lmp" interpolation="smooth-step">0 0; 0.25 0; 0.45 0.12; 0.55 0.3; 0.62 0.3; 0.75 0</excitation>
    <excitation target="lt" interpolation="smooth-step">0 0; 0.3 0; 0.5 0.12; 0.62 0.12; 0.75 0</excitation>
    <excitation target="lm" interpolation="smooth-step">0 0; 0.3 0; 0.5 0.1; 0.62 0.1; 0.75 0</excitation>
    <excitation target="rmp" interpolation="smooth-step">0 0; 0.3 0; 0.5 0.1; 0.62 0.1; 0.75 0</excitation>
    <excitation target="rsp" interpolation="smooth-step">0 0; 0.4 0; 0.5 0.15; 0.62 0.15; 0.75 0</excitation>
  </excitations>
  <outputs sampling_hz="200"/>
</scenario>
