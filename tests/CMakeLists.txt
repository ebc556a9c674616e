# Extra ctest tests beyond the GoogleTest binary.

# Install the current build into a scratch prefix, then build and run a tiny
# downstream project that uses find_package(nicemesh). Needs the library and
# the CLI built (cmake --install installs both).
add_test(NAME install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${PROJECT_BINARY_DIR}/install-test
    -DCONFIG=$<CONFIG>
    -DSANITIZE=${NICEMESH_SANITIZE}
    -DCMAKE_BUILD_TYPE_OF_PARENT=${CMAKE_BUILD_TYPE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
# Configuring and building a project takes a while on a busy machine.
set_tests_properties(install_and_consume PROPERTIES TIMEOUT 300 LABELS install)
