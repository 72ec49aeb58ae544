# proxemics_write_variant(OF FROM TO OUT): writes OUT, a copy of the file OF with the text FROM
# replaced by TO (which must occur), for the tests that feed a program one changed value.
function(proxemics_write_variant of from to out)
  file(READ "${of}" _text)
  string(FIND "${_text}" "${from}" _at)
  if(_at EQUAL -1)
    message(FATAL_ERROR "'${from}' does not occur in ${of}")
  endif()
  string(REPLACE "${from}" "${to}" _text "${_text}")
  file(WRITE "${out}" "${_text}")
endfunction()
