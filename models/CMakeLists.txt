# Jaw models generated from the shared anatomical data at build time, into the build tree
# (${PROJECT_BINARY_DIR}/models/...). Data files are never copied into the source tree.

# fem_jaw: the ArtiSynth FEM jaw (Sagl et al. 2019), converted by `jawsim convert fem-jaw`
# (docs/fem-jaw-conversion.md): fem_jaw.urdf (FEM disks) and fem_jaw_rigid.urdf (rigid TMJ).
set(JAWSIM_FEM_JAW_DATA_DIR "${JAWSIM_SHARED_DIR}/anatomy/fem_jaw")
if(EXISTS "${JAWSIM_FEM_JAW_DATA_DIR}/model.yaml")
  set(_fem_jaw_out "${PROJECT_BINARY_DIR}/models/fem_jaw")
  set(_fem_jaw_inputs model.yaml mandible_with_cartilage_teeth.obj hyoid.obj
      cartilage_mandible_left.obj cartilage_mandible_right.obj
      cartilage_skull_left.obj cartilage_skull_right.obj disc_left.obj disc_right_v2.obj)
  list(TRANSFORM _fem_jaw_inputs PREPEND "${JAWSIM_FEM_JAW_DATA_DIR}/")
  add_custom_command(
    OUTPUT "${_fem_jaw_out}/fem_jaw.urdf" "${_fem_jaw_out}/fem_jaw_rigid.urdf"
    COMMAND jawsim convert fem-jaw --data "${JAWSIM_FEM_JAW_DATA_DIR}" --out "${_fem_jaw_out}"
    DEPENDS jawsim ${_fem_jaw_inputs}
    COMMENT "Converting ${JAWSIM_FEM_JAW_DATA_DIR} into ${_fem_jaw_out}/fem_jaw.urdf and fem_jaw_rigid.urdf"
    VERBATIM)
  add_custom_target(fem_jaw_model ALL DEPENDS "${_fem_jaw_out}/fem_jaw.urdf" "${_fem_jaw_out}/fem_jaw_rigid.urdf")
else()
  message(STATUS "jawsim: ${JAWSIM_FEM_JAW_DATA_DIR}/model.yaml not found; the fem_jaw model is not generated "
                 "(set JAWSIM_SHARED_DIR to the shared data folder)")
endif()

# parametric_jaw: jawsim's own jaw, generated from published figures (`jawsim make-model
# parametric`, models/README.md). The defaults are committed in models/parametric_jaw/; this target
# regenerates them into the build tree (a test compares the committed files with a fresh generation).
set(_parametric_out "${PROJECT_BINARY_DIR}/models/parametric_jaw")
add_custom_command(
  OUTPUT "${_parametric_out}/parametric_jaw.urdf" "${_parametric_out}/parametric_jaw_rigid.urdf"
  COMMAND jawsim make-model parametric --out "${_parametric_out}"
  DEPENDS jawsim
  COMMENT "Generating the parametric jaw into ${_parametric_out}"
  VERBATIM)
add_custom_target(parametric_jaw_model DEPENDS "${_parametric_out}/parametric_jaw.urdf"
                                               "${_parametric_out}/parametric_jaw_rigid.urdf")
