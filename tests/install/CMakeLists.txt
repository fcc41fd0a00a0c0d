# Installing on lab PCs (issue 16): where the program finds its bundled files, and the Debian
# package of this build tree end to end (package_test.sh says what it checks).
balance_test(install_resource_paths_test SOURCES resource_paths_test.cpp LIBS balance_resource_paths)
target_compile_definitions(install_resource_paths_test PRIVATE BALANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The package is made from whatever this build tree holds (the sanitizer build's program in CI:
# CPack packages any build type), so the test costs one cpack run, not a second build.
add_test(NAME install.package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION} ${BALANCE_GIT_REVISION})
set_tests_properties(install.package PROPERTIES LABELS install COST 60 TIMEOUT 900)
