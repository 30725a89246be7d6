# Run at build time (cmake -P): writes OUTPUT, the manual page, from `ARAP --man` (the program's own options and
# keys), and OUTPUT.gz beside it, compressed as Debian ships manual pages (gzip -9n, no name or time stamp).
execute_process(COMMAND "${ARAP}" --man OUTPUT_FILE "${OUTPUT}.tmp" RESULT_VARIABLE failed ERROR_VARIABLE err)
if(failed)
  file(REMOVE "${OUTPUT}.tmp")
  message(FATAL_ERROR "${ARAP} --man failed (${failed}): ${err}")
endif()
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
find_program(GZIP gzip REQUIRED)
execute_process(COMMAND "${GZIP}" -9n -c "${OUTPUT}" OUTPUT_FILE "${OUTPUT}.gz" RESULT_VARIABLE failed)
if(failed)
  message(FATAL_ERROR "gzip could not compress ${OUTPUT}.")
endif()
