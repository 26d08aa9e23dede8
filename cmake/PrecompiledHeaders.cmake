# Precompiled headers: build time only. Every translation unit of the library, the CLI, the tests
# and the Python module parses Eigen and the standard library again (about 3 s per file, a third
# of the CI build); compiled once per target group instead, they are parsed once. Nothing else
# changes: the project's own headers stay out of the PCH (their include order still matters to
# the build), so a file that forgets an #include of a standard or Eigen header still compiles
# here and fails in a -DAFMPC_PCH=OFF build.
option(AFMPC_PCH "Precompile the standard library and Eigen headers (build time only)" ON)

set(AFMPC_PCH_HEADERS <algorithm> <array> <cmath> <cstdint> <limits> <memory> <optional> <span>
    <string> <string_view> <utility> <vector> <Eigen/Dense>)

# afmpc_precompile_headers(<target> [EXTRA <header>...]): a PCH of AFMPC_PCH_HEADERS (and EXTRA)
# for <target>. afmpc_reuse_precompiled_headers(<target> <from>): <target> uses <from>'s PCH
# (the two must be compiled with the same flags and definitions that reach those headers).
function(afmpc_precompile_headers target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "EXTRA")
  if(AFMPC_PCH)
    target_precompile_headers(${target} PRIVATE ${AFMPC_PCH_HEADERS} ${arg_EXTRA})
  endif()
endfunction()

function(afmpc_reuse_precompiled_headers target from)
  if(AFMPC_PCH)
    target_precompile_headers(${target} REUSE_FROM ${from})
  endif()
endfunction()
