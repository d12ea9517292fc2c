<?xml version="1.0"?>
<!-- Mesh convergence of the FEM disks: both disks remeshed by TetGen with target edge lengths
     of 0.5, 0.45, 0.4, 0.35 and 0.3 mm (the <disk> attribute max_edge_length, a length in the
     model's length_unit, mm here and in the anatomical model; it bounds the tet volume by a
     regular tet's, docs/model-format.md), compared with the finest mesh. Without the attribute
     the default jaw's disks are meshed from their surfaces alone (about 7.7k tets each). The
     models keep the disk surfaces as they are (preserve_surface="true"; the default jaw's have
     a mean edge of 0.58 mm), so the refinement is of the interior.
     Cost (measured on the 2-core development machine): at 0.5 mm each disk of the default jaw
     has about 38k tets, and its 0.05 s disk settle and first 5 ms took 46 s; the tet count
     grows about as 1/edge^3 (0.3 mm: about 4.6 times as many), the cost faster.

     The first 0.2 s of the maximum opening: the default jaw's disks run that far without a step
     cut (models/README.md), so every mesh is compared over the same motion. Remove <time> for
     the whole opening, e.g. on the anatomical model:
     `jawsim sweep sweeps/mesh_convergence.xml --model build/models/fem_jaw/fem_jaw.urdf`.
     summary.json holds each disk's peak stresses over the samples and elements (no
     percentiles), so those are the stress figures. -->
<sweep version="1" name="mesh_convergence">
  <description>Disk mesh convergence: target edge length 0.5 to 0.3 mm, the first 0.2 s of the opening</description>
  <scenario file="../scenarios/open.xml"/>
  <model file="../models/parametric_jaw/parametric_jaw.urdf"/>
  <time duration_s="0.2"/>

  <parameter name="max_edge_mm" values="0.5 0.45 0.4 0.35 0.3">
    <set path="robot/jawsim/disk[@name='disk_left']" attribute="max_edge_length"/>
    <set path="robot/jawsim/disk[@name='disk_right']" attribute="max_edge_length"/>
  </parameter>
  <reference variant="max_edge_mm_0.3"/>

  <figure name="disk_left_tets" summary="disks.left.tets"/>
  <figure name="disk_right_tets" summary="disks.right.tets"/>
  <figure name="disk_left_peak_von_mises_pa" summary="disks.left.peak_von_mises_pa"/>
  <figure name="disk_right_peak_von_mises_pa" summary="disks.right.peak_von_mises_pa"/>
  <figure name="disk_left_peak_max_principal_pa" summary="disks.left.peak_max_principal_pa"/>
  <figure name="disk_right_peak_max_principal_pa" summary="disks.right.peak_max_principal_pa"/>
  <figure name="peak_contact_pressure_pa" summary="peak_contact_pressure_pa"/>
  <figure name="max_gap_m" summary="max_interincisal_gap_m"/>
  <figure name="incisor_z_max_abs_diff_m" table="states.sto" column="incisor_z_m" statistic="max_abs_diff_to_reference"/>
  <figure name="step_cuts" summary="step_cuts"/>
  <figure name="wall_time_s" summary="wall_time_s"/>
</sweep>
