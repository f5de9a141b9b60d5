# ociocheck exits 0 even for some failures; demand its "passed" verdict and no errors.
execute_process(COMMAND ${OCIOCHECK} --iconfig ${CONFIG} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
message("${out}${err}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "Validation \\*\\*\n+passed" OR out MATCHES "ERROR")
  message(FATAL_ERROR "ociocheck did not pass ${CONFIG}")
endif()
