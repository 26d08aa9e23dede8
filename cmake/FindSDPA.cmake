# FindSDPA: the SDPA semidefinite-programming library (Debian libsdpa-dev: a static libsdpa.a)
# and what it needs to link: MUMPS (sequential), LAPACK, BLAS and threads.
# Defines SDPA_FOUND and the imported target SDPA::SDPA.
include(FindPackageHandleStandardArgs)
find_path(SDPA_INCLUDE_DIR sdpa_call.h)
find_library(SDPA_LIBRARY sdpa)
find_library(SDPA_MUMPS_LIBRARY dmumps_seq)
find_package(LAPACK QUIET)
find_package(Threads QUIET)
find_package_handle_standard_args(SDPA REQUIRED_VARS SDPA_LIBRARY SDPA_INCLUDE_DIR SDPA_MUMPS_LIBRARY LAPACK_FOUND
                                  Threads_FOUND)
if(SDPA_FOUND AND NOT TARGET SDPA::SDPA)
  add_library(SDPA::SDPA UNKNOWN IMPORTED)
  set_target_properties(SDPA::SDPA PROPERTIES IMPORTED_LOCATION "${SDPA_LIBRARY}"
                        INTERFACE_INCLUDE_DIRECTORIES "${SDPA_INCLUDE_DIR}"
                        INTERFACE_LINK_LIBRARIES "${SDPA_MUMPS_LIBRARY};${LAPACK_LIBRARIES};Threads::Threads")
endif()
mark_as_advanced(SDPA_INCLUDE_DIR SDPA_LIBRARY SDPA_MUMPS_LIBRARY)
