# cmake -P driver for the fis_eval tests (see ../fis_eval.cmake).
#   -DFIS_EVAL=... -DFLL=... -DROWS=... then either
#   -DCOMPARE=fis_compare -DREF=... -DOUT=...   : output must agree with the reference, or
#   -DEXPECT_ERROR=regex -DEXPECT_RC=status      : exit status EXPECT_RC (1 a bad file or row, 2 a
#                                                  bad command line) and stderr matching regex.
execute_process(COMMAND "${FIS_EVAL}" ${FLL} INPUT_FILE "${ROWS}" OUTPUT_VARIABLE out ERROR_VARIABLE err
                RESULT_VARIABLE rc)
if(DEFINED EXPECT_ERROR)
  if(NOT rc STREQUAL "${EXPECT_RC}")
    message(FATAL_ERROR "fis_eval exited with ${rc}, expected ${EXPECT_RC}; stdout:\n${out}\nstderr:\n${err}")
  endif()
  if(NOT err MATCHES "${EXPECT_ERROR}")
    message(FATAL_ERROR "fis_eval stderr does not match '${EXPECT_ERROR}':\n${err}")
  endif()
  message(STATUS "fis_eval failed as expected (${rc}): ${err}")
  return()
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fis_eval failed (${rc}):\n${err}")
endif()
file(WRITE "${OUT}" "${out}")
execute_process(COMMAND "${COMPARE}" "${OUT}" "${REF}" RESULT_VARIABLE rc2)
if(NOT rc2 EQUAL 0)
  message(FATAL_ERROR "fis_eval output ${OUT} differs from the fuzzylite reference ${REF}")
endif()
