# ctest script (cmake -P): installs the current build into a fresh prefix,
# then configures, builds and runs tests/consumer against that prefix.
#   -DBUILD_DIR=...  the nicemesh build to install
#   -DSOURCE_DIR=... the nicemesh source tree
#   -DWORK_DIR=...   scratch directory (wiped first)
#   -DCONFIG=...     build configuration (multi-config generators)
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_consumer.cmake: -D${var}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/consumer-build")

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install/consumer test: ${what} failed (${rc}): ${ARGN}")
  endif()
endfunction()

set(config_args)
if(CONFIG)
  set(config_args --config "${CONFIG}")
endif()

run_step("cmake --install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}" ${config_args})

# Pass the sanitizer flags on: an instrumented static library needs the
# sanitizer runtime at link time.
set(extra_args)
if(SANITIZE)
  list(APPEND extra_args "-DCMAKE_CXX_FLAGS=-fsanitize=${SANITIZE}"
       "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=${SANITIZE}")
endif()
if(CMAKE_BUILD_TYPE_OF_PARENT)
  list(APPEND extra_args "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE_OF_PARENT}")
endif()

run_step("configure the consumer"
  ${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/consumer" -B "${consumer_build}"
  "-DCMAKE_PREFIX_PATH=${prefix}" ${extra_args})
run_step("build the consumer" ${CMAKE_COMMAND} --build "${consumer_build}" ${config_args})

set(exe "${consumer_build}/consumer")
if(CONFIG AND EXISTS "${consumer_build}/${CONFIG}/consumer")
  set(exe "${consumer_build}/${CONFIG}/consumer")
endif()
run_step("run the consumer" "${exe}")
message(STATUS "install/consumer test: OK")
