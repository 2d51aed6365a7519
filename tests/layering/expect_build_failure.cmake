# Builds TARGET in BUILD_DIR and passes only if the build fails because HEADER
# cannot be found — a failure for any other reason is reported as an error.
execute_process(
  COMMAND "${CMAKE_COMMAND}" --build "${BUILD_DIR}" --target "${TARGET}"
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(result EQUAL 0)
  message(FATAL_ERROR "${TARGET} compiled, but it includes <${HEADER}>, which its layer must not see")
endif()
string(FIND "${out}${err}" "${HEADER}: No such file or directory" found)
if(found EQUAL -1)
  message(FATAL_ERROR "${TARGET} failed for another reason than the missing <${HEADER}>:\n${out}\n${err}")
endif()
message(STATUS "${TARGET}: <${HEADER}> is not visible to this layer — ok")
