<?xml version="1.0"?>
<!--
  parametric_jaw: jawsim's own default jaw, written by `jawsim make-model parametric`
  (plugin/src/make_model/). Generated file: regenerate it rather than editing it.
  TMJs generated from published figures: eminence slope 40 deg, eminence height 7 mm, disk bands 3 / 1 / 2 mm (posterior / intermediate / anterior), cartilage 0.4 mm.
  Muscles, ligaments, bite planes, markers, frames and mass: the ArtiSynth jaw lineage
  (Hannam et al. 2008, J. Biomech. 41(5):1069-1076; Sagl et al. 2019, Front. Physiol. 10:1156),
  figures of the data set amir-abdi/artisynth-rl (MIT, (c) 2018 Amir Abdi), transcribed in
  plugin/src/make_model/lineage_jaw_data.cpp. Frames: world = skull frame (+x subject left,
  +y posterior, +z superior); the mandible frame is the lineage's jaw frame. See models/README.md.
  Variant: FEM TMJ disks between elastic-foundation cartilage layers, held by disk ligaments.
-->
<robot name="parametric_jaw">
  <link name="skull">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/fossa_left.obj" scale="0.001 0.001 0.001"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/fossa_right.obj" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <link name="mandible">
    <inertial>
      <origin xyz="-0.0001800691284 -0.003622426888 -0.002377893309" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0002142096747" ixy="4.760205258e-06" ixz="-8.404108181e-06" iyy="0.0002644534691" iyz="-8.364428262e-05" izz="0.0003182454959"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/condyle_left.obj" scale="0.001 0.001 0.001"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/condyle_right.obj" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <link name="hyoid"/>
  <joint name="mandible_joint" type="floating">
    <parent link="skull"/>
    <child link="mandible"/>
    <origin xyz="0.00449293 -0.0492765 -0.046699" rpy="0 0 0"/>
  </joint>
  <joint name="hyoid_joint" type="fixed">
    <parent link="skull"/>
    <child link="hyoid"/>
    <origin xyz="0.006292288 -0.029315105 -0.093141151" rpy="0 0 0"/>
  </joint>
  <jawsim version="1" length_unit="mm">
    <gravity acceleration_m_per_s2="0 0 -9.8"/>
    <body_damping body="mandible" linear_Ns_per_m="50" angular_Nms_per_rad="0.0001"/>
    <marker name="lower_incisor" body="mandible" point="-2.1160982 -44.925281 6.397254"/>
    <marker name="c_r" body="mandible" point="11.78414 -40.028263 6.164881"/>
    <marker name="m6_r" body="mandible" point="24.904182 -18.405213 4.911614"/>
    <marker name="pm5_r" body="mandible" point="20.767833 -28.547513 4.784871"/>
    <marker name="pm4_r" body="mandible" point="17.05059 -34.528796 4.763759"/>
    <marker name="upper_incisor" body="skull" point="2.3768318 -94.201781 -40.301746"/>
    <marker name="jaw_ligament_l" body="mandible" point="52.827772 37.917972 39.613027"/>
    <marker name="jaw_ligament_r" body="mandible" point="-49.9944 40.204392 38.755645"/>
    <marker name="skull_ligament_r" body="skull" point="-44.941075 -2.024094 -0.831066"/>
    <marker name="skull_ligament_l" body="skull" point="55.33877 -3.137865 -0.504122"/>
    <marker name="lat_caps_l" body="mandible" point="62.010512 38.702142 38.663712"/>
    <marker name="med_caps_l" body="mandible" point="40.083312 44.135062 41.508687"/>
    <marker name="lat_caps_r" body="mandible" point="-61.072439 42.816622 37.651865"/>
    <marker name="med_caps_r" body="mandible" point="-39.887439 47.141222 38.415645"/>
    <marker name="rTmjOuterPosterior" body="mandible" point="-60.486419 44.7052872 36.33364"/>
    <marker name="rTmjOuterAnterior" body="mandible" point="-60.542666 40.8452785 36.374689"/>
    <marker name="rTmjInnerPosterior" body="mandible" point="-40.486419 47.7052872 37.33364"/>
    <marker name="rTmjInnerAnterior" body="mandible" point="-40.542666 43.8452785 37.374689"/>
    <marker name="rCapsulePosterior" body="skull" point="-47.049736 1.4312215 -5.324311"/>
    <marker name="rCapsuleAnterior" body="skull" point="-48.569322 -18.338951 1.7008584"/>
    <marker name="lTmjOuterPosterior" body="mandible" point="60.960602 41.8566135 39.7068977"/>
    <marker name="lTmjOuterAnterior" body="mandible" point="61.443659 38.119529 40.2188959"/>
    <marker name="lTmjInnerPosterior" body="mandible" point="39.44239 45.8566135 40.7068977"/>
    <marker name="lTmjInnerAnterior" body="mandible" point="40.443659 42.119529 41.2188959"/>
    <marker name="lCapsulePosterior" body="skull" point="56.613578 -1.363587 -4.6223223"/>
    <marker name="lCapsuleAnterior" body="skull" point="53.626018 -18.755689 1.7161942"/>
    <marker name="condyle_left" body="mandible" point="51.06207 41.8215 42.209"/>
    <marker name="condyle_right" body="mandible" point="-50.38293 44.3455 40.299"/>
    <interincisal upper="upper_incisor" lower="lower_incisor"/>
    <condyle_markers left="condyle_left" right="condyle_right"/>
    <muscle name="rat" law="peck" max_force_N="158" optimal_length="initial" max_length_ratio="1.269790839" tendon_ratio="0.5" passive_fraction="0.015">
      <origin body="skull" point="-46.97013 -48.449439 40.37318"/>
      <insertion body="mandible" point="-40.309236 21.34373 19.537949"/>
    </muscle>
    <muscle name="lat" law="peck" max_force_N="158" optimal_length="initial" max_length_ratio="1.269790839" tendon_ratio="0.5" passive_fraction="0.015">
      <origin body="skull" point="54.473563 -47.360126 42.173689"/>
      <insertion body="mandible" point="37.923014 17.369068 22.03508"/>
    </muscle>
    <muscle name="rmt" law="peck" max_force_N="95.6" optimal_length="initial" max_length_ratio="1.418629388" tendon_ratio="0.48" passive_fraction="0.015">
      <origin body="skull" point="-66.586327 -0.485484 46.193891"/>
      <insertion body="mandible" point="-51.425941 12.125968 47.132727"/>
    </muscle>
    <muscle name="lmt" law="peck" max_force_N="95.6" optimal_length="initial" max_length_ratio="1.418629388" tendon_ratio="0.48" passive_fraction="0.015">
      <origin body="skull" point="71.06237 -14.091587 51.873681"/>
      <insertion body="mandible" point="50.794257 9.687821 53.854891"/>
    </muscle>
    <muscle name="rpt" law="peck" max_force_N="75.6" optimal_length="initial" max_length_ratio="1.310854623" tendon_ratio="0.51" passive_fraction="0.015">
      <origin body="skull" point="-67.111301 29.19257 26.608314"/>
      <insertion body="mandible" point="-51.425941 12.125968 47.132727"/>
    </muscle>
    <muscle name="lpt" law="peck" max_force_N="75.6" optimal_length="initial" max_length_ratio="1.310854623" tendon_ratio="0.51" passive_fraction="0.015">
      <origin body="skull" point="75.729553 16.35228 28.862392"/>
      <insertion body="mandible" point="50.794257 9.687821 53.854891"/>
    </muscle>
    <muscle name="rsm" law="peck" max_force_N="190.4" optimal_length="initial" max_length_ratio="1.299650214" tendon_ratio="0.46" passive_fraction="0.015">
      <origin body="skull" point="-50.709793 -49.038873 -13.978188"/>
      <insertion body="mandible" point="-45.908507 21.082901 -11.503054"/>
    </muscle>
    <muscle name="lsm" law="peck" max_force_N="190.4" optimal_length="initial" max_length_ratio="1.299650214" tendon_ratio="0.46" passive_fraction="0.015">
      <origin body="skull" point="56.389613 -54.153328 -14.548243"/>
      <insertion body="mandible" point="46.480937 19.271372 -10.447406"/>
    </muscle>
    <muscle name="rdm" law="peck" max_force_N="81.6" optimal_length="initial" max_length_ratio="1.542827657" tendon_ratio="0.29" passive_fraction="0.015">
      <origin body="skull" point="-58.412728 -27.167691 -5.91795"/>
      <insertion body="mandible" point="-48.815112 28.399911 11.05402"/>
    </muscle>
    <muscle name="ldm" law="peck" max_force_N="81.6" optimal_length="initial" max_length_ratio="1.542827657" tendon_ratio="0.29" passive_fraction="0.015">
      <origin body="skull" point="65.639951 -27.522186 -4.514685"/>
      <insertion body="mandible" point="48.942218 26.387636 16.847403"/>
    </muscle>
    <muscle name="rmp" law="peck" max_force_N="174.8" optimal_length="initial" max_length_ratio="1.249814861" tendon_ratio="0.64" passive_fraction="0.015">
      <origin body="skull" point="-18.367443 -27.470691 -20.187683"/>
      <insertion body="mandible" point="-41.683731 27.465588 -12.656034"/>
    </muscle>
    <muscle name="lmp" law="peck" max_force_N="174.8" optimal_length="initial" max_length_ratio="1.249814861" tendon_ratio="0.64" passive_fraction="0.015">
      <origin body="skull" point="28.52599 -32.914032 -18.35427"/>
      <insertion body="mandible" point="41.804853 23.368853 -9.759747"/>
    </muscle>
    <muscle name="rsp" law="peck" max_force_N="28.671429" optimal_length="initial" max_length_ratio="1.36101083" tendon_ratio="0" passive_fraction="0.015">
      <origin body="skull" point="-26.392279 -23.460137 -0.392087"/>
      <insertion body="mandible" point="-48.67634 40.407454 40.20936"/>
    </muscle>
    <muscle name="lsp" law="peck" max_force_N="28.671429" optimal_length="initial" max_length_ratio="1.36101083" tendon_ratio="0" passive_fraction="0.015">
      <origin body="skull" point="37.666092 -25.385023 2.694259"/>
      <insertion body="mandible" point="51.280132 38.971137 41.381442"/>
    </muscle>
    <muscle name="rip" law="peck" max_force_N="66.9" optimal_length="initial" max_length_ratio="1.317460317" tendon_ratio="0" passive_fraction="0.015">
      <origin body="mandible" point="-48.912298 40.672631 36.765858"/>
      <insertion body="skull" point="-18.243087 -29.030945 -8.613799"/>
    </muscle>
    <muscle name="lip" law="peck" max_force_N="66.9" optimal_length="initial" max_length_ratio="1.317460317" tendon_ratio="0" passive_fraction="0.015">
      <origin body="mandible" point="49.934374 38.366415 38.160067"/>
      <insertion body="skull" point="27.366066 -30.495081 -6.572023"/>
    </muscle>
    <muscle name="rad" law="peck" max_force_N="40" optimal_length="initial" max_length_ratio="1.284900285" tendon_ratio="0" passive_fraction="0.015">
      <origin body="hyoid" point="-12.83892 -4.276504 2.899015"/>
      <insertion body="mandible" point="-14.006233 -25.883432 -31.677966"/>
    </muscle>
    <muscle name="lad" law="peck" max_force_N="40" optimal_length="initial" max_length_ratio="1.284900285" tendon_ratio="0" passive_fraction="0.015">
      <origin body="hyoid" point="14.376892 -3.676921 2.899016"/>
      <insertion body="mandible" point="12.525339 -27.771347 -31.655938"/>
    </muscle>
    <muscle name="ram" law="peck" max_force_N="35.4" optimal_length="initial" max_length_ratio="1.284900285" tendon_ratio="0" passive_fraction="0.015">
      <origin body="mandible" point="-16.067709 -16.611192 -21.00484"/>
      <insertion body="hyoid" point="-2.22496 -12.876497 1.07302"/>
    </muscle>
    <muscle name="lam" law="peck" max_force_N="35.4" optimal_length="initial" max_length_ratio="1.284900285" tendon_ratio="0" passive_fraction="0.015">
      <origin body="mandible" point="16.617555 -17.108202 -21.753451"/>
      <insertion body="hyoid" point="3.199134 -13.322859 0.869108"/>
    </muscle>
    <muscle name="rpm" law="peck" max_force_N="35.4" optimal_length="initial" max_length_ratio="1.284900285" tendon_ratio="0" passive_fraction="0.015">
      <origin body="mandible" point="-25.441875 7.362242 -8.519651"/>
      <insertion body="hyoid" point="-8.480425 -9.471004 0.153346"/>
    </muscle>
    <muscle name="lpm" law="peck" max_force_N="35.4" optimal_length="initial" max_length_ratio="1.284900285" tendon_ratio="0" passive_fraction="0.015">
      <origin body="mandible" point="25.431938 4.891323 -7.861951"/>
      <insertion body="hyoid" point="10.336943 -9.887317 0.464932"/>
    </muscle>
    <muscle name="rgh" law="peck" max_force_N="32" optimal_length="initial" max_length_ratio="1.284900285" tendon_ratio="0" passive_fraction="0.015">
      <origin body="hyoid" point="-2.631015 -8.518028 3.160381"/>
      <insertion body="mandible" point="-5.64512 -30.953966 -32.210809"/>
    </muscle>
    <muscle name="lgh" law="peck" max_force_N="32" optimal_length="initial" max_length_ratio="1.284900285" tendon_ratio="0" passive_fraction="0.015">
      <origin body="hyoid" point="2.085691 -8.905775 3.322056"/>
      <insertion body="mandible" point="5.230079 -31.779202 -32.355544"/>
    </muscle>
    <muscle_group name="lmy" members="lam lpm"/>
    <muscle_group name="rmy" members="ram rpm"/>
    <muscle_group name="bi_my" members="lmy rmy"/>
    <muscle_group name="llp" members="lip lsp"/>
    <muscle_group name="rlp" members="rip rsp"/>
    <muscle_group name="bi_lp" members="llp rlp"/>
    <muscle_group name="lt" members="lat lmt lpt"/>
    <muscle_group name="rt" members="rat rmt rpt"/>
    <muscle_group name="bi_t" members="lt rt"/>
    <muscle_group name="lm" members="ldm lsm"/>
    <muscle_group name="rm" members="rdm rsm"/>
    <muscle_group name="bi_m" members="lm rm"/>
    <muscle_group name="lhopen" members="lad lmy lgh"/>
    <muscle_group name="rhopen" members="rad rmy rgh"/>
    <muscle_group name="bi_hopen" members="lhopen rhopen"/>
    <muscle_group name="lpro" members="llp"/>
    <muscle_group name="rpro" members="rlp"/>
    <muscle_group name="bi_pro" members="lpro rpro"/>
    <muscle_group name="lopen" members="lhopen lpro"/>
    <muscle_group name="ropen" members="rhopen rpro"/>
    <muscle_group name="bi_open" members="lopen ropen"/>
    <muscle_group name="lclose" members="lt lm lmp"/>
    <muscle_group name="rclose" members="rt rm rmp"/>
    <muscle_group name="bi_close" members="lclose rclose"/>
    <muscle_group name="closers" members="bi_close"/>
    <muscle_group name="openers" members="bi_open"/>
    <ligament name="capsule_left" stiffness_N_per_m="2450" rest_length="initial" slack="7.5">
      <point body="skull" point="56.613578 -1.363587 -4.6223223"/>
      <point body="mandible" point="60.960602 41.8566135 39.7068977"/>
      <point body="mandible" point="61.443659 38.119529 40.2188959"/>
      <point body="mandible" point="40.443659 42.119529 41.2188959"/>
      <point body="mandible" point="39.44239 45.8566135 40.7068977"/>
      <point body="skull" point="56.613578 -1.363587 -4.6223223"/>
    </ligament>
    <ligament name="capsule_right" stiffness_N_per_m="2450" rest_length="initial" slack="7.5">
      <point body="skull" point="-47.049736 1.4312215 -5.324311"/>
      <point body="mandible" point="-60.486419 44.7052872 36.33364"/>
      <point body="mandible" point="-60.542666 40.8452785 36.374689"/>
      <point body="mandible" point="-40.542666 43.8452785 37.374689"/>
      <point body="mandible" point="-40.486419 47.7052872 37.33364"/>
      <point body="skull" point="-47.049736 1.4312215 -5.324311"/>
    </ligament>
    <disk name="disk_left" side="left" mass_kg="0.0006" rayleigh_mass_per_s="40" rayleigh_stiffness_s="10" surface="meshes/disk_left.obj" radius_edge_ratio="2" preserve_surface="true">
      <mooney_rivlin c1_pa="900000" c2_pa="900" bulk_modulus_pa="90000000" bulk_potential="logarithmic"/>
    </disk>
    <disk name="disk_right" side="right" mass_kg="0.0006" rayleigh_mass_per_s="40" rayleigh_stiffness_s="10" surface="meshes/disk_right.obj" radius_edge_ratio="2" preserve_surface="true">
      <mooney_rivlin c1_pa="900000" c2_pa="900" bulk_modulus_pa="90000000" bulk_potential="logarithmic"/>
    </disk>
    <cartilage name="cartilage_mandible_left" body="mandible" mesh="meshes/condyle_left.obj" kind="articular" thickness="0.4" youngs_modulus_pa="2700000" poissons_ratio="0.49" damping_n_s_per_m="175"/>
    <cartilage name="cartilage_skull_left" body="skull" mesh="meshes/fossa_left.obj" kind="articular" thickness="0.4" youngs_modulus_pa="2700000" poissons_ratio="0.49" damping_n_s_per_m="175"/>
    <cartilage name="cartilage_mandible_right" body="mandible" mesh="meshes/condyle_right.obj" kind="articular" thickness="0.4" youngs_modulus_pa="2700000" poissons_ratio="0.49" damping_n_s_per_m="175"/>
    <cartilage name="cartilage_skull_right" body="skull" mesh="meshes/fossa_right.obj" kind="articular" thickness="0.4" youngs_modulus_pa="2700000" poissons_ratio="0.49" damping_n_s_per_m="175"/>
    <disk_contact name="disk_left_mandible" disk="disk_left" cartilage="cartilage_mandible_left" area="shared"/>
    <disk_contact name="disk_left_skull" disk="disk_left" cartilage="cartilage_skull_left" area="shared"/>
    <disk_contact name="disk_right_mandible" disk="disk_right" cartilage="cartilage_mandible_right" area="shared"/>
    <disk_contact name="disk_right_skull" disk="disk_right" cartilage="cartilage_skull_right" area="shared"/>
    <disk_ligament name="anterior_left" disk="disk_left" stiffness_N_per_m="250000" damping_Ns_per_m="50" slack="4" initial_length="straight">
      <attachment nodes="785 786 882 693 881 692 883 980 979 787 784 694 605 606 880 691"/>
      <anchor body="mandible" point="52.827772 37.917972 39.613027"/>
      <wrap_cylinder center="50.31907 42.4058 41.9905" axis="0.964280963 -0.248668436 -0.0912482" radius="4"/>
    </disk_ligament>
    <disk_ligament name="anterior_right" disk="disk_right" stiffness_N_per_m="250000" damping_Ns_per_m="50" slack="4" initial_length="straight">
      <attachment nodes="785 786 882 693 881 692 883 980 979 787 784 694 605 606 880 691"/>
      <anchor body="mandible" point="-49.9944 40.204392 38.755645"/>
      <wrap_cylinder center="-49.88653 44.18151 39.94377" axis="0.987781609 0.103969227 0.116094328" radius="4"/>
    </disk_ligament>
    <disk_ligament name="posterior_left" disk="disk_left" stiffness_N_per_m="250000" damping_Ns_per_m="50" slack="7.5">
      <attachment nodes="738 739 648 649 833 834 647 740 737 564 832 563 650 565 835 930"/>
      <anchor body="skull" point="55.33877 -3.137865 -0.504122"/>
    </disk_ligament>
    <disk_ligament name="posterior_right" disk="disk_right" stiffness_N_per_m="250000" damping_Ns_per_m="50" slack="7.5">
      <attachment nodes="738 739 648 649 833 834 647 740 737 564 832 563 650 565 835 930"/>
      <anchor body="skull" point="-44.941075 -2.024094 -0.831066"/>
    </disk_ligament>
    <disk_ligament name="lateral_left" disk="disk_left" stiffness_N_per_m="250000" damping_Ns_per_m="50" slack="2.5">
      <attachment nodes="809 715 905 808 906 810 1003 716 907 1909 1813 714 807 626 904 1002"/>
      <anchor body="mandible" point="62.010512 38.702142 38.663712"/>
    </disk_ligament>
    <disk_ligament name="lateral_right" disk="disk_right" stiffness_N_per_m="250000" damping_Ns_per_m="50" slack="2.5">
      <attachment nodes="858 762 857 763 955 956 859 761 1862 671 954 856 764 1863 1861 672"/>
      <anchor body="mandible" point="-61.072439 42.816622 37.651865"/>
    </disk_ligament>
    <disk_ligament name="medial_left" disk="disk_left" stiffness_N_per_m="250000" damping_Ns_per_m="50" slack="1.9">
      <attachment nodes="858 762 857 763 955 956 859 761 1862 671 954 856 764 1863 1861 672"/>
      <anchor body="mandible" point="40.083312 44.135062 41.508687"/>
    </disk_ligament>
    <disk_ligament name="medial_right" disk="disk_right" stiffness_N_per_m="250000" damping_Ns_per_m="50" slack="1.9">
      <attachment nodes="809 715 905 808 906 810 1003 716 907 1909 1813 714 807 626 904 1002"/>
      <anchor body="mandible" point="-39.887439 47.141222 38.415645"/>
    </disk_ligament>
    <bite_plane name="BiteICP" stiffness="2000000" exponent="1" dissipation_s_per_m="2">
      <point body="mandible" point="-2.26103 -44.0217 6.87158"/>
      <plane body="skull" point="2.2319 -93.2982 -39.82742" normal="0 0 -1"/>
    </bite_plane>
    <bite_plane name="Brux_M6" stiffness="2000000" exponent="1" dissipation_s_per_m="2">
      <point body="mandible" point="24.9041 -18.4052 4.9116"/>
      <plane body="skull" point="29.39703 -67.6817 -41.7874" normal="-0.587785252 0 -0.809016994"/>
    </bite_plane>
    <bite_plane name="Brux_C" stiffness="2000000" exponent="1" dissipation_s_per_m="2">
      <point body="mandible" point="11.8622 -39.9166 6.1264"/>
      <plane body="skull" point="16.35513 -89.1931 -40.5726" normal="-0.739942112 0.258819045 -0.620885153"/>
    </bite_plane>
    <bite_plane name="Brux_PM5" stiffness="2000000" exponent="1" dissipation_s_per_m="2">
      <point body="mandible" point="20.7678 -28.5475 4.78484"/>
      <plane body="skull" point="25.26073 -77.824 -41.91416" normal="-0.64278761 0 -0.766044443"/>
    </bite_plane>
    <bite_plane name="Brux_PM4" stiffness="2000000" exponent="1" dissipation_s_per_m="2">
      <point body="mandible" point="17.0506 -34.5288 4.7637"/>
      <plane body="skull" point="21.54353 -83.8053 -41.9353" normal="-0.7193398 0 -0.69465837"/>
    </bite_plane>
    <bite_plane name="Brux_M6_right" stiffness="2000000" exponent="1" dissipation_s_per_m="2">
      <point body="mandible" point="-24.9041 -18.4052 4.9116"/>
      <plane body="skull" point="-20.41117 -67.6817 -41.7874" normal="0.587785252 0 -0.809016994"/>
    </bite_plane>
    <bite_plane name="Brux_C_right" stiffness="2000000" exponent="1" dissipation_s_per_m="2">
      <point body="mandible" point="-11.8622 -39.9166 6.1264"/>
      <plane body="skull" point="-7.36927 -89.1931 -40.5726" normal="0.739942112 0.258819045 -0.620885153"/>
    </bite_plane>
    <bite_plane name="Brux_PM5_right" stiffness="2000000" exponent="1" dissipation_s_per_m="2">
      <point body="mandible" point="-20.7678 -28.5475 4.78484"/>
      <plane body="skull" point="-16.27487 -77.824 -41.91416" normal="0.64278761 0 -0.766044443"/>
    </bite_plane>
    <bite_plane name="Brux_PM4_right" stiffness="2000000" exponent="1" dissipation_s_per_m="2">
      <point body="mandible" point="-17.0506 -34.5288 4.7637"/>
      <plane body="skull" point="-12.55767 -83.8053 -41.9353" normal="0.7193398 0 -0.69465837"/>
    </bite_plane>
  </jawsim>
</robot>
