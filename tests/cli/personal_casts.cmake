# personal_casts (docs/reproduction.md): every option changes the result (the header line, which
# echoes the options, is dropped before comparing), bad values are refused with exit status 2 and
# a message naming the option, and the newcomers line has its agreed form.
set(_pc_check "${CMAKE_CURRENT_LIST_DIR}/scripts/check.cmake")
set(_pc_options "${CMAKE_CURRENT_LIST_DIR}/scripts/options_change.cmake")
set(_pc_base "--casts|3|--cast-seed|1001|--seeds|3|--tours|20")
add_test(NAME "cli: personal_casts every option changes the result"
  COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:personal_casts> "-DBASE=${_pc_base}|--answer|reaction"
          "-DVARIANTS=--curve;--newcomers|5;--people|ellipse;--people|differ;--baseline|random;--baseline|stay;--population|0"
          "-DDROP=^#[^\n]*\n" -P "${_pc_options}")
# The posterior's reaction options and --reaction-noise matter where reactions are many: without
# the population prior, with noisy reactions, on ten casts.
add_test(NAME "cli: personal_casts every reaction option changes the result"
  COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:personal_casts>
          "-DBASE=--casts|10|--cast-seed|1001|--seeds|3|--tours|10|--answer|reaction|--population|0|--reaction-noise|0.1"
          "-DVARIANTS=--reaction-noise|0.3;--caution|0;--reaction-sd|0.005;--outlier|0.9"
          "-DDROP=^#[^\n]*\n" -P "${_pc_options}")
add_test(NAME "cli: personal_casts --belief-flip changes the result for people outside the model"
  COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:personal_casts> "-DBASE=${_pc_base}|--answer|reaction|--people|ellipse"
          "-DVARIANTS=--belief-flip|0.45" "-DDROP=^#[^\n]*\n" -P "${_pc_options}")
add_test(NAME "cli: personal_casts --newcomers prints the share with the prior and the initial means"
  COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:personal_casts>
          "-DARGS=${_pc_base}|--answer|yes-no|--newcomers|10" -DEXPECT_RC=0
          "-DEXPECT_STDOUT=\nnewcomers at their first meeting inside \\[B_p, B_i\\]: prior [01]\\.[0-9][0-9], initial means [01]\\.[0-9][0-9]\n"
          -P "${_pc_check}")
foreach(_case "--reaction-noise|-0.1" "--reaction-noise|nan" "--baseline|best" "--people|circle" "--newcomers|0"
              "--belief-flip|0.5" "--reaction-sd|0" "--outlier|1" "--caution|101" "--population|1" "--answer|maybe")
  string(REGEX REPLACE "\\|.*" "" _option "${_case}")
  add_test(NAME "cli: personal_casts refuses ${_case}"
    COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:personal_casts> "-DARGS=${_case}" -DEXPECT_RC=2
            "-DEXPECT_STDERR=^personal_casts: ${_option}: " -P "${_pc_check}")
endforeach()
