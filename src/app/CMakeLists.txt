# The command line as a library (so tests can call it) and the executable.
file(GLOB OAC_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM OAC_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(oac_app STATIC ${OAC_APP_SOURCES})
target_link_libraries(oac_app PUBLIC oac_harness oac_results oac_strategies PRIVATE oac_experiments oac_skills oac_sim oac_core CLI11::CLI11)
add_executable(oacbench main.cpp)
target_link_libraries(oacbench PRIVATE oac_app)
