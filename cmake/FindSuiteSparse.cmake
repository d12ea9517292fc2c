# FindSuiteSparse: SuiteSparse 5.x ships no CMake config (Debian 12: 5.12), so look for the
# headers under include/suitesparse and the libraries by name.
#
# Components: CHOLMOD, UMFPACK (each with its AMD/COLAMD/CAMD/CCOLAMD/SuiteSparse_config deps).
# Imported targets: SuiteSparse::CHOLMOD, SuiteSparse::UMFPACK.
include(FindPackageHandleStandardArgs)

find_path(SuiteSparse_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(SuiteSparse_config_LIBRARY NAMES suitesparseconfig)
foreach(_dep amd colamd camd ccolamd)
  string(TOUPPER ${_dep} _DEP)
  find_library(SuiteSparse_${_DEP}_LIBRARY NAMES ${_dep})
endforeach()
find_library(SuiteSparse_CHOLMOD_LIBRARY NAMES cholmod)
find_library(SuiteSparse_UMFPACK_LIBRARY NAMES umfpack)

set(_suitesparse_required SuiteSparse_INCLUDE_DIR SuiteSparse_config_LIBRARY)
foreach(_c ${SuiteSparse_FIND_COMPONENTS})
  if(SuiteSparse_${_c}_LIBRARY)
    set(SuiteSparse_${_c}_FOUND TRUE)
  endif()
endforeach()
find_package_handle_standard_args(SuiteSparse
  REQUIRED_VARS ${_suitesparse_required} HANDLE_COMPONENTS)

if(SuiteSparse_FOUND AND NOT TARGET SuiteSparse::config)
  add_library(SuiteSparse::config UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::config PROPERTIES
    IMPORTED_LOCATION "${SuiteSparse_config_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
  set(_ordering)
  foreach(_DEP AMD COLAMD CAMD CCOLAMD)
    if(SuiteSparse_${_DEP}_LIBRARY)
      add_library(SuiteSparse::${_DEP} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${_DEP} PROPERTIES
        IMPORTED_LOCATION "${SuiteSparse_${_DEP}_LIBRARY}"
        INTERFACE_LINK_LIBRARIES SuiteSparse::config)
      list(APPEND _ordering SuiteSparse::${_DEP})
    endif()
  endforeach()
  foreach(_c CHOLMOD UMFPACK)
    if(SuiteSparse_${_c}_FOUND)
      add_library(SuiteSparse::${_c} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${_c} PROPERTIES
        IMPORTED_LOCATION "${SuiteSparse_${_c}_LIBRARY}"
        INTERFACE_LINK_LIBRARIES "${_ordering}")
    endif()
  endforeach()
  if(TARGET SuiteSparse::UMFPACK AND TARGET SuiteSparse::CHOLMOD)
    set_property(TARGET SuiteSparse::UMFPACK APPEND PROPERTY INTERFACE_LINK_LIBRARIES SuiteSparse::CHOLMOD)
  endif()
endif()
mark_as_advanced(SuiteSparse_INCLUDE_DIR SuiteSparse_config_LIBRARY SuiteSparse_CHOLMOD_LIBRARY
                 SuiteSparse_UMFPACK_LIBRARY)
