# field_eval: hand-computed values (Eq. 1-4, docs/model.md), errors naming the key, and the raster outputs.
set(_fe_check "${CMAKE_CURRENT_LIST_DIR}/scripts/check.cmake")
set(_fe_data "${PROJECT_SOURCE_DIR}/tests/data/social")
set(_fe_out "${PROJECT_BINARY_DIR}/tests/field_eval_out")
file(MAKE_DIRECTORY "${_fe_out}")

# Person a at (0, 0) facing +x, σ_si 0.4; person b at (2, 0) facing −x, σ_si 0.5; σ_f0 0.5.
#   (1, 0):   both 1 m in front: β = 1/(2·0.25) = 2 each → F = 2e⁻²
#   (0, 0.4): a beside (β_si = 0.5), b 2 m in front, 0.4 m aside (β = 8 + 0.32)
#   (-1, 0):  a 1 m behind (σ_f0: β = 2), b 3 m in front (β = 18)
add_test(NAME "cli: field_eval prints F and each f_i (hand-computed)"
  COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:field_eval>"
    "-DARGS=${_fe_data}/field_eval_two.json" "-DINPUT=${_fe_data}/field_eval_points.txt"
    -DEXPECT_RC=0
    [=[-DEXPECT_STDOUT=^0\.270670566473225[0-9]* 0\.135335283236612[0-9]* 0\.135335283236612[0-9]*.0\.606774255576859[0-9]* 0\.606530659712633[0-9]* 0\.000243595864225[0-9]*.0\.135335298466592[0-9]* 0\.135335283236612[0-9]* 1\.52299797447[0-9]*e-08.$]=]
    -P "${_fe_check}")

# A scenario (or input) that must fail with exit code 1 and a message matching `regex`.
function(proxemics_field_eval_error name scenario input regex)
  add_test(NAME "cli: field_eval ${name}"
    COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:field_eval>" "-DARGS=${_fe_data}/${scenario}"
      "-DINPUT=${_fe_data}/${input}" -DEXPECT_RC=1 "-DEXPECT_STDERR=${regex}" -P "${_fe_check}")
endfunction()
proxemics_field_eval_error("names a missing key" field_eval_missing_facing.json
  field_eval_points.txt [=[field_eval_missing_facing\.json: people\[1\]\.facing: is missing]=])
proxemics_field_eval_error("names a missing field parameter" field_eval_missing_sigma_f0.json
  field_eval_points.txt [=[field_eval_missing_sigma_f0\.json: field\.sigma_f0: is missing]=])
proxemics_field_eval_error("rejects an unknown key" field_eval_unknown_key.json
  field_eval_points.txt [=[field_eval_unknown_key\.json: people\[0\]\.facng: is not a known key]=])
proxemics_field_eval_error("reports a bad value naming the person" field_eval_bad_relationship.json
  field_eval_points.txt [=[field_eval_bad_relationship\.json: people\[0\]\.relationship: must be in \[0, 1\]]=])
proxemics_field_eval_error("reports malformed JSON" field_eval_malformed.json
  field_eval_points.txt [=[^field_eval: [^ ]*field_eval_malformed\.json: line [0-9]+, column [0-9]+: not valid JSON: ]=])
proxemics_field_eval_error("reports a bad input line" field_eval_two.json field_eval_two.json
  "^field_eval: stdin:1: expected two finite numbers 'x y' \\(got '{'\\)")
add_test(NAME "cli: field_eval usage errors"
  COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:field_eval>"
    "-DARGS=${_fe_data}/field_eval_two.json|--grid|0.05" -DEXPECT_RC=2
    "-DEXPECT_STDERR=^field_eval: --grid: needs --png FILE and/or --pgm BASENAME\nusage: field_eval " -P "${_fe_check}")

# The raster: map_server PGM + YAML (and the PNG when stb is available).
set(_fe_files "${_fe_out}/two.pgm|${_fe_out}/two.yaml")
set(_fe_args "${_fe_data}/field_eval_two.json|--grid|0.05|--pgm|${_fe_out}/two")
if(PROXEMICS_STB_INCLUDE_DIR)
  string(APPEND _fe_files "|${_fe_out}/two.png")
  string(APPEND _fe_args "|--png|${_fe_out}/two.png")
endif()
add_test(NAME "cli: field_eval --grid writes the map files"
  COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:field_eval>" "-DARGS=${_fe_args}"
    -DEXPECT_RC=0 "-DEXPECT_FILES=${_fe_files}"
    [=[-DEXPECT_STDOUT=^grid 140 x 120 cells of 0\.05 m, origin \(-2, -5\); max F 0\.9]=]
    -P "${_fe_check}")
