# Build-system tests: a project that uses an installed proxemics through find_package, and one
# that embeds it with add_subdirectory. Each builds and runs tests/consumer/main.cpp; the first
# also builds and runs README.md's "On your robot" program (the io component).
set(_work "${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME "build: find_package consumer of an installed prefix"
  COMMAND "${CMAKE_COMMAND}"
    -DMODE=installed
    -DPROXEMICS_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DPROXEMICS_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/installed
    -DWORK_DIR=${_work}/installed-work
    -DEXPECT_OMPL=${PROXEMICS_HAVE_OMPL}
    -DEXPECT_IO=${PROXEMICS_HAVE_IO}
    -DCXX=${CMAKE_CXX_COMPILER}
    -DCXX_STANDARD=${CMAKE_CXX_STANDARD}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake")
add_test(NAME "build: add_subdirectory consumer"
  COMMAND "${CMAKE_COMMAND}"
    -DMODE=subdir
    -DPROXEMICS_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/subdir
    -DWORK_DIR=${_work}/subdir-work
    -DCXX=${CMAKE_CXX_COMPILER}
    -DCXX_STANDARD=${CMAKE_CXX_STANDARD}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake")
set_tests_properties("build: find_package consumer of an installed prefix" "build: add_subdirectory consumer"
  PROPERTIES RESOURCE_LOCK proxemics_build_tree TIMEOUT 600)
