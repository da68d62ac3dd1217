add_library(oac_core STATIC rng.cpp paths.cpp)
# The shipped models and scenarios are found through this path unless OACBENCH_DATA_DIR is set.
set_source_files_properties(paths.cpp PROPERTIES COMPILE_DEFINITIONS "${OACBENCH_SOURCE_DIR_DEFINITION}")
