# Optional Python support: the `mfal` package (python/) and the bridge
# plugins that host Python environments and policies
# (plugins/simulators/python-env, plugins/controllers/python-policy).
# Needs Python's development files (embedding and modules) and pybind11;
# without them it is skipped with a message and MFAL_WITH_PYTHON is OFF.
# The interpreter must import numpy (the package's arrays, the bridge
# plugins' environments): by default the first python3 on PATH that does, so
# a numpy-less pyenv or virtualenv shim ahead of the system's does not win;
# or name it with -DPython3_EXECUTABLE=...
function(mfal_python_has_numpy result candidate)
  execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
  if(NOT status EQUAL 0)
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()
if(NOT DEFINED Python3_EXECUTABLE)
  find_program(MFAL_PYTHON3 NAMES python3 VALIDATOR mfal_python_has_numpy)
  if(MFAL_PYTHON3)
    set(Python3_EXECUTABLE "${MFAL_PYTHON3}")
  endif()
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module Development.Embed)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(MFAL_WITH_PYTHON ON)
  message(STATUS "mfal Python support: ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")
else()
  set(MFAL_WITH_PYTHON OFF)
  message(STATUS "mfal Python support: skipped (install python3-dev and pybind11-dev)")
endif()
