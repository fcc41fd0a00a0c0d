# Unity builds for the targets whose compile time is template instantiation repeated in every
# file (CLI11, nlohmann-json, GoogleTest, Eigen): eight sources per translation unit, so each
# header's templates are instantiated and compiled once per eight files. Measured on
# balance_app under the sanitizers: 462 s of compile CPU as 30 files, 137 s as 4 units
# (docs/development.md, "How fast the tests are"). The price: names at file scope must be
# unique within a target, and touching one file recompiles its unit. Test files (not the benchmarks, which are not unity-built) keep their
# helpers in `namespace { namespace BALANCE_UNITY_ID {`: a name unique per file in a unity
# build (CMake's UNITY_BUILD_UNIQUE_ID), empty otherwise (an anonymous namespace in an
# anonymous namespace). BALANCE_UNITY=OFF compiles file by file (e.g. to find a missing
# include).
option(BALANCE_UNITY "Unity builds (8 files per unit) for the command line and the tests" ON)

function(balance_unity target)
  if(BALANCE_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8
                                               UNITY_BUILD_UNIQUE_ID BALANCE_UNITY_ID)
  else()
    target_compile_definitions(${target} PRIVATE BALANCE_UNITY_ID=)
  endif()
endfunction()
