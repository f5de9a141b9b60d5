# spectrace writes its own config (and the LUTs it names) into DIR; ociocheck validates it there.
# ociocheck exits 0 even for some failures; demand its "passed" verdict and no errors.
execute_process(COMMAND ${SPECTRACE} colors --write-config ${DIR} RESULT_VARIABLE wrote)
if(NOT wrote EQUAL 0)
  message(FATAL_ERROR "spectrace colors --write-config ${DIR} failed")
endif()
set(CONFIG ${DIR}/spectrace.ocio)
execute_process(COMMAND ${OCIOCHECK} --iconfig ${CONFIG} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
message("${out}${err}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "Validation \\*\\*\n+passed" OR out MATCHES "ERROR")
  message(FATAL_ERROR "ociocheck did not pass ${CONFIG}")
endif()
