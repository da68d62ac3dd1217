# MuJoCo from the pinned wheel in the checkout's Python environment (.venv,
# made by tools/setup.sh). The wheel ships the C library and its headers
# (mujoco.HEADERS_DIR, the shared library beside it in the package folder);
# this makes the imported target mujoco::mujoco from them, with the library's
# folder in every target's rpath so build/oacbench runs without activating the
# environment. Only the pinned version is accepted: one MuJoCo is supported.

set(OACBENCH_PYTHON "${CMAKE_SOURCE_DIR}/.venv/bin/python" CACHE FILEPATH
    "The Python of oacbench's environment, holding the pinned mujoco wheel")

file(STRINGS "${CMAKE_SOURCE_DIR}/tools/requirements.txt" _oac_mujoco_pin REGEX "^mujoco==")
string(REGEX REPLACE "^mujoco==([0-9.]+).*" "\\1" OACBENCH_MUJOCO_VERSION "${_oac_mujoco_pin}")

set(_oac_mujoco_howto
    "MuJoCo ${OACBENCH_MUJOCO_VERSION} is needed from the Python package index, in the checkout's environment: "
    "run tools/setup.sh, or ${OACBENCH_PYTHON} -m pip install mujoco==${OACBENCH_MUJOCO_VERSION}")

if(NOT EXISTS "${OACBENCH_PYTHON}")
  message(FATAL_ERROR "no Python environment at ${OACBENCH_PYTHON}. " ${_oac_mujoco_howto})
endif()
execute_process(
  COMMAND "${OACBENCH_PYTHON}" -c
          "import os, mujoco; print(mujoco.__version__); print(mujoco.HEADERS_DIR); print(os.path.dirname(mujoco.__file__))"
  OUTPUT_VARIABLE _oac_mujoco_out ERROR_VARIABLE _oac_mujoco_err RESULT_VARIABLE _oac_mujoco_rc
  OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _oac_mujoco_rc EQUAL 0)
  string(STRIP "${_oac_mujoco_err}" _oac_mujoco_err)
  string(REGEX REPLACE ".*\n" "" _oac_mujoco_err "${_oac_mujoco_err}")  # the exception's line
  message(FATAL_ERROR "the environment's Python cannot import mujoco (${_oac_mujoco_err}). " ${_oac_mujoco_howto})
endif()
string(REPLACE "\n" ";" _oac_mujoco_out "${_oac_mujoco_out}")
list(GET _oac_mujoco_out 0 _oac_mujoco_found)
list(GET _oac_mujoco_out 1 _oac_mujoco_headers)
list(GET _oac_mujoco_out 2 OACBENCH_MUJOCO_DIR)
if(NOT _oac_mujoco_found VERSION_EQUAL OACBENCH_MUJOCO_VERSION)
  message(FATAL_ERROR "the environment has MuJoCo ${_oac_mujoco_found}. " ${_oac_mujoco_howto})
endif()
# HEADERS_DIR is .../include/mujoco; sources include <mujoco/mujoco.h>.
get_filename_component(_oac_mujoco_include "${_oac_mujoco_headers}" DIRECTORY)
set(_oac_mujoco_library "${OACBENCH_MUJOCO_DIR}/libmujoco.so.${OACBENCH_MUJOCO_VERSION}")
if(NOT EXISTS "${_oac_mujoco_library}" OR NOT EXISTS "${_oac_mujoco_headers}/mujoco.h")
  message(FATAL_ERROR "the mujoco wheel in ${OACBENCH_MUJOCO_DIR} has no C library or headers "
                      "(${_oac_mujoco_library}). " ${_oac_mujoco_howto})
endif()

add_library(mujoco::mujoco SHARED IMPORTED GLOBAL)
set_target_properties(mujoco::mujoco PROPERTIES
  IMPORTED_LOCATION "${_oac_mujoco_library}"
  IMPORTED_SONAME "libmujoco.so.${OACBENCH_MUJOCO_VERSION}"
  INTERFACE_INCLUDE_DIRECTORIES "${_oac_mujoco_include}")
# The wheel's library folder in the rpath of everything built (the build tree
# is where oacbench runs from).
list(APPEND CMAKE_BUILD_RPATH "${OACBENCH_MUJOCO_DIR}")
message(STATUS "MuJoCo ${OACBENCH_MUJOCO_VERSION} from the wheel in ${OACBENCH_MUJOCO_DIR}")
