<?xml version="1.0"?>
<!-- Mesh convergence of the FEM disks (Sagl et al. 2019 remeshed the left disk from about 7.5k to
     20k tets and found the stress maps within 2.7 % of each other, on average, above 8000
     elements). Both disks of the default jaw are remeshed by TetGen with the <disk> attribute
     max_edge_length (mm, the model's length_unit; it bounds the tet volume by a regular tet's of
     that edge, docs/model-format.md) at 1.0, 0.9, 0.8, 0.7 and 0.65 mm: measured on the default
     jaw's left disk 8.5k, 10.3k, 12.7k, 16.8k and 20.2k tets (the surface alone gives 6.2k).
     The paper's "edge lengths" of 0.5 to 0.3 mm name other meshes: here 0.5 mm gives about 38k
     tets per disk. The disk surfaces are kept (preserve_surface="true"), so every mesh shares
     the surface nodes, and the figures *_map_difference compare each disk's nodal stress there
     with the finest mesh's at the last frame (Σ|σ − σ_ref| / Σ|σ_ref|, the paper's measure).

     The first 0.08 s of the maximum opening: the default jaw's disks run every mesh that far, but
     not much further (measured over 0.2 s: the 1.0, 0.8, 0.7 and 0.65 mm meshes failed at
     0.089-0.191 s, models/README.md). scenarios/sweeps/mesh_convergence_fem_jaw.xml runs the paper's
     whole opening on the anatomical model. -->
<sweep version="1" name="mesh_convergence">
  <description>Disk mesh convergence: 8.5k to 20k tets per disk, the first 0.08 s of the opening</description>
  <scenario file="../open.xml"/>
  <model file="../../models/parametric_jaw/parametric_jaw.urdf"/>
  <time duration_s="0.08"/>

  <parameter name="max_edge_mm" values="1.0 0.9 0.8 0.7 0.65">
    <set path="robot/jawsim/disk[@name='disk_left']" attribute="max_edge_length"/>
    <set path="robot/jawsim/disk[@name='disk_right']" attribute="max_edge_length"/>
  </parameter>
  <reference variant="max_edge_mm_0.65"/>

  <figure name="disk_left_tets" summary="disks.left.tets"/>
  <figure name="disk_right_tets" summary="disks.right.tets"/>
  <figure name="disk_left_peak_von_mises_pa" summary="disks.left.peak_von_mises_pa"/>
  <figure name="disk_right_peak_von_mises_pa" summary="disks.right.peak_von_mises_pa"/>
  <figure name="disk_left_peak_max_principal_pa" summary="disks.left.peak_max_principal_pa"/>
  <figure name="disk_right_peak_max_principal_pa" summary="disks.right.peak_max_principal_pa"/>
  <figure name="disk_left_von_mises_map_difference" disk="disk_left" field="von_mises_pa"/>
  <figure name="disk_right_von_mises_map_difference" disk="disk_right" field="von_mises_pa"/>
  <figure name="disk_left_max_principal_map_difference" disk="disk_left" field="max_principal_pa"/>
  <figure name="disk_right_max_principal_map_difference" disk="disk_right" field="max_principal_pa"/>
  <figure name="peak_contact_pressure_pa" summary="peak_contact_pressure_pa"/>
  <figure name="max_gap_m" summary="max_interincisal_gap_m"/>
  <figure name="incisor_z_max_abs_diff_m" table="states.sto" column="incisor_z_m" statistic="max_abs_diff_to_reference"/>
  <figure name="step_cuts" summary="step_cuts"/>
  <figure name="wall_time_s" summary="wall_time_s"/>
</sweep>
