file(GLOB OAC_STRATEGIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_strategies STATIC ${OAC_STRATEGIES_SOURCES})
target_link_libraries(oac_strategies PUBLIC oac_harness oac_grasp oac_vision oac_render oac_core PRIVATE oac_sim)
