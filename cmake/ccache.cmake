# Compile through ccache when it is installed (Debian's ccache; scripts/deps.sh installs it).
# A clean clone (CI) starts with an empty cache, so this speeds up rebuilds only: the same
# sources rebuilt in another build directory or after a `touch`, a branch switched back.
# Without ccache, or with -DBALANCE_CCACHE=OFF, or with a launcher of one's own
# (-DCMAKE_CXX_COMPILER_LAUNCHER=...), the build is the same.
option(BALANCE_CCACHE "Compile through ccache when it is found" ON)
if(BALANCE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(BALANCE_CCACHE_PROGRAM ccache)
  if(BALANCE_CCACHE_PROGRAM)
    set(CMAKE_C_COMPILER_LAUNCHER ${BALANCE_CCACHE_PROGRAM})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${BALANCE_CCACHE_PROGRAM})
  endif()
endif()
