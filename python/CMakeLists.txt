# The Python module `proxemics` (docs/python.md): pybind11 bindings of the field, the fuzzy engine,
# the personal memory and the planner, built against Debian's /usr/bin/python3 (with numpy) unless
# PROXEMICS_PYTHON_EXECUTABLE names another interpreter. The compiled part is proxemics/_core*.so,
# beside the package's __init__.py, in <build>/python/proxemics/ (PYTHONPATH=<build>/python).
if(NOT PROXEMICS_PYTHON_EXECUTABLE)
  find_program(PROXEMICS_PYTHON_EXECUTABLE python3 PATHS /usr/bin NO_DEFAULT_PATH)
endif()
set(PROXEMICS_PYTHON_EXECUTABLE "${PROXEMICS_PYTHON_EXECUTABLE}" CACHE FILEPATH
    "The Python interpreter the module is built for (default: Debian's /usr/bin/python3)")
set(_missing "")
if(PROXEMICS_PYTHON_EXECUTABLE)
  set(Python3_EXECUTABLE "${PROXEMICS_PYTHON_EXECUTABLE}")
  find_package(Python3 3.7 QUIET COMPONENTS Interpreter Development.Module)
endif()
if(NOT Python3_FOUND)
  list(APPEND _missing "Python 3 interpreter and headers (python3-dev)")
else()
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy"
                  RESULT_VARIABLE _numpy_rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT _numpy_rc EQUAL 0)
    list(APPEND _missing "numpy for ${Python3_EXECUTABLE} (python3-numpy)")
  endif()
  find_package(pybind11 2.10 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    list(APPEND _missing "pybind11 >= 2.10 (pybind11-dev)")
  endif()
endif()
if(NOT PROXEMICS_HAVE_IO)
  list(APPEND _missing "nlohmann-json (the memory file)")
endif()
if(_missing)
  message(STATUS "proxemics: Python module not built (missing: ${_missing}; scripts/deps.sh lists the Debian packages)")
  set(PROXEMICS_HAVE_PYTHON OFF PARENT_SCOPE)
  return()
endif()
set(PROXEMICS_HAVE_PYTHON ON PARENT_SCOPE)
message(STATUS "proxemics: Python module built for ${Python3_EXECUTABLE} (${Python3_VERSION})")

if(NOT COMMAND proxemics_strict)
  include(ProxemicsWarnings)
endif()

# One translation unit per area: they compile in parallel and a change rebuilds one of them.
set(_package_dir "${CMAKE_CURRENT_BINARY_DIR}/proxemics")
pybind11_add_module(proxemics_python MODULE NO_EXTRAS  # no LTO: a serial link of minutes
  src/module.cpp src/social.cpp src/fuzzy.cpp src/personal.cpp src/planning.cpp)
target_link_libraries(proxemics_python PRIVATE proxemics::proxemics proxemics::io)
set_target_properties(proxemics_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY "${_package_dir}" CXX_EXTENSIONS OFF)
proxemics_strict(proxemics_python)
configure_file(proxemics/__init__.py "${_package_dir}/__init__.py" COPYONLY)
set(PROXEMICS_PYTHON_PATH "${CMAKE_CURRENT_BINARY_DIR}" PARENT_SCOPE)

# ---- Install into the interpreter's platlib under the install prefix: on Debian (scheme
# posix_local, whose "local/" is the /usr/local of the prefix) <prefix>/lib/python3.X/dist-packages,
# read by Debian's Python for the default prefix /usr/local; elsewhere the scheme's own path
# (<prefix>/lib/python3.X/site-packages). PROXEMICS_PYTHON_INSTALL_DIR overrides it.
if(PROXEMICS_INSTALL)
  if(NOT PROXEMICS_PYTHON_INSTALL_DIR)
    execute_process(COMMAND "${Python3_EXECUTABLE}" -c [=[
import os, sysconfig
get = getattr(sysconfig, "get_default_scheme", None)
scheme = get() if get else sysconfig._get_default_scheme()
path = os.path.relpath(sysconfig.get_path("platlib", scheme, vars={"base": "/B", "platbase": "/B"}), "/B")
if scheme == "posix_local" and path.startswith("local" + os.sep):
    path = path[len("local" + os.sep):]
print(path, end="")
]=] OUTPUT_VARIABLE _platlib RESULT_VARIABLE _rc)
    if(NOT _rc EQUAL 0 OR NOT _platlib)
      message(FATAL_ERROR "proxemics: cannot read the platlib of ${Python3_EXECUTABLE}")
    endif()
    set(PROXEMICS_PYTHON_INSTALL_DIR "${_platlib}" CACHE PATH
        "Where cmake --install puts the Python package (relative: under the install prefix)")
  endif()
  install(TARGETS proxemics_python LIBRARY DESTINATION "${PROXEMICS_PYTHON_INSTALL_DIR}/proxemics")
  install(FILES proxemics/__init__.py DESTINATION "${PROXEMICS_PYTHON_INSTALL_DIR}/proxemics")
endif()

if(PROXEMICS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(PROXEMICS_BUILD_BENCHMARKS)
  # The C++ side of benchmarks/python_vs_cpp.py, compiled with the module's flags (no
  # -march=native), so that the ratio measures the binding, not the instruction set.
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(python_vs_cpp "${PROJECT_SOURCE_DIR}/benchmarks/python/python_vs_cpp.cpp")
    target_link_libraries(python_vs_cpp PRIVATE proxemics::proxemics benchmark::benchmark)
    proxemics_strict(python_vs_cpp)
  endif()
endif()
