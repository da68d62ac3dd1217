file(GLOB OAC_EXPERIMENTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_experiments STATIC ${OAC_EXPERIMENTS_SOURCES})
target_link_libraries(oac_experiments PUBLIC oac_strategies oac_skills oac_scoring oac_harness oac_learning oac_tactile oac_grasp oac_vision oac_robot oac_embodiment
                                              oac_render oac_sim oac_core)
