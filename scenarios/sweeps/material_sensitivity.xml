<?xml version="1.0"?>
<!-- The disk material study of Sagl et al. (2019): the maximum opening (scenarios/open.xml) run
     15 times with the disks' Mooney-Rivlin constants one order of magnitude below and above the
     paper's C1 = 9e5 Pa, and two orders below and above its C2 = 9e2 Pa (both disks alike; the
     bulk modulus stays 9e7 Pa). The paper compares each run's mid-incisal point with the
     reference run's (C1 = 9e5, C2 = 9e2): the largest distance over the opening was at most
     0.24 mm laterally (x), 0.25 mm anteroposteriorly (y) and 1.45 mm vertically (z).
     The variants are named c1_<C1>__c2_<C2>, e.g. c1_9e4__c2_9e2.

     Runs on the project's FEM-disk default jaw; the converted anatomical model has the same
     disk names and units: `jawsim sweep scenarios/sweeps/material_sensitivity.xml
     --model build/models/fem_jaw/fem_jaw.urdf`. A variant whose run fails (a tet inverts, say)
     is recorded as failed with that reason; a <time duration_s="0.2"/> here shortens every run. -->
<sweep version="1" name="material_sensitivity">
  <description>Disk material sensitivity of the maximum opening (Sagl et al. 2019): C1 x C2, 15 runs</description>
  <scenario file="../open.xml"/>
  <model file="../../models/parametric_jaw/parametric_jaw.urdf"/>

  <parameter name="c1" values="9e4 9e5 9e6">
    <set path="robot/jawsim/disk[@name='disk_left']/mooney_rivlin" attribute="c1_pa"/>
    <set path="robot/jawsim/disk[@name='disk_right']/mooney_rivlin" attribute="c1_pa"/>
  </parameter>
  <parameter name="c2" values="9 9e1 9e2 9e3 9e4">
    <set path="robot/jawsim/disk[@name='disk_left']/mooney_rivlin" attribute="c2_pa"/>
    <set path="robot/jawsim/disk[@name='disk_right']/mooney_rivlin" attribute="c2_pa"/>
  </parameter>
  <reference variant="c1_9e5__c2_9e2"/>

  <!-- The paper's figures: how far the mid-incisal point moves from the reference run's, per axis. -->
  <figure name="incisor_x_max_abs_diff_m" table="states.sto" column="incisor_x_m" statistic="max_abs_diff_to_reference"/>
  <figure name="incisor_y_max_abs_diff_m" table="states.sto" column="incisor_y_m" statistic="max_abs_diff_to_reference"/>
  <figure name="incisor_z_max_abs_diff_m" table="states.sto" column="incisor_z_m" statistic="max_abs_diff_to_reference"/>
  <figure name="max_gap_m" summary="max_interincisal_gap_m"/>
  <figure name="disk_left_peak_von_mises_pa" summary="disks.left.peak_von_mises_pa"/>
  <figure name="disk_right_peak_von_mises_pa" summary="disks.right.peak_von_mises_pa"/>
  <figure name="disk_left_peak_max_principal_pa" summary="disks.left.peak_max_principal_pa"/>
  <figure name="disk_right_peak_max_principal_pa" summary="disks.right.peak_max_principal_pa"/>
  <figure name="peak_contact_pressure_pa" summary="peak_contact_pressure_pa"/>
  <figure name="step_cuts" summary="step_cuts"/>
  <figure name="wall_time_s" summary="wall_time_s"/>
</sweep>
