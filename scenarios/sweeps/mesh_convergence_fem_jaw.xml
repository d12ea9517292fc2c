<?xml version="1.0"?>
<!-- Mesh convergence of the FEM disks on the anatomical model, as Sagl et al. (2019) did it: the
     left disk remeshed from about 8k to 20k tets, the stress maps compared (the paper: within
     2.7 % of each other, on average, above 8000 elements). Both disks of the converted model
     (build/models/fem_jaw/fem_jaw.urdf, made by the build from ../shared/anatomy; a fresh clone
     without that data has no such model) are remeshed by TetGen with the <disk> attribute
     max_edge_length (mm; a regular tet's volume bounds the tets') at 1.4, 1.3, 1.25 and 1.2 mm,
     and from the surface alone (the model as converted, as the paper's 8353-tet left disk):
     measured left-disk counts 10.8k, 14.5k, about 16k, 18.4k and 8.4k. The anatomical disks are
     meshed from their surfaces with `-pQ`, which keeps the surface vertices, so every mesh
     shares the surface nodes, where the *_map_difference figures compare each disk's nodal
     stress with the finest mesh's at the end of the whole maximum opening (0.75 s). -->
<sweep version="1" name="mesh_convergence_fem_jaw">
  <description>Disk mesh convergence on the anatomical model: 8.4k to 18.4k tets for the left disk, the whole opening</description>
  <scenario file="../open.xml"/>
  <model file="../../build/models/fem_jaw/fem_jaw.urdf"/>

  <parameter name="max_edge_mm" values="1.4 1.3 1.25 1.2">
    <set path="robot/jawsim/disk[@name='disk_left']" attribute="max_edge_length"/>
    <set path="robot/jawsim/disk[@name='disk_right']" attribute="max_edge_length"/>
  </parameter>
  <variant name="surface_only"/>
  <reference variant="max_edge_mm_1.2"/>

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
