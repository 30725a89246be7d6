# CTest: installs the build (cmake --install BUILD --prefix WORK/prefix), then builds and runs the consumer project
# against that prefix alone, and runs the installed `arap --version` and `arap deform`; the manual page must be there.
#   cmake -DBUILD=<build folder> -DSOURCE=<tests/install> -DWORK=<scratch folder> -DSCENE=<data/bar.json>
#         -P install_check.cmake
file(REMOVE_RECURSE "${WORK}")
set(prefix "${WORK}/prefix")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE failed OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(failed)
    message(FATAL_ERROR "failed (${failed}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install "${BUILD}" --prefix "${prefix}")
foreach(file bin/arap share/man/man1/arap.1.gz include/arap/solver.h include/arap/version.h lib/cmake/arap/arapConfig.cmake)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "cmake --install put no ${file} in ${prefix}.")
  endif()
endforeach()
if(EXISTS "${prefix}/include/arap/pick")
  message(FATAL_ERROR "the viewer's picker header was installed with the core's.")
endif()

run(${CMAKE_COMMAND} -S "${SOURCE}/consumer" -B "${WORK}/consumer" -G Ninja "-DCMAKE_PREFIX_PATH=${prefix}"
    -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build "${WORK}/consumer")
run("${WORK}/consumer/arap_consumer")
message(STATUS "${out}")

run("${prefix}/bin/arap" --version)
if(NOT out MATCHES "^arap [0-9]+\\.[0-9]+\\.[0-9]+ \\(commit [0-9a-f+unknow]+\\)")
  message(FATAL_ERROR "arap --version printed '${out}'.")
endif()
message(STATUS "${out}")

run("${prefix}/bin/arap" deform --scene "${SCENE}" -o "${WORK}/deformed.off")
if(NOT EXISTS "${WORK}/deformed.off")
  message(FATAL_ERROR "the installed arap deform wrote no ${WORK}/deformed.off.")
endif()
