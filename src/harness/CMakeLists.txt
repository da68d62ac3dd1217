file(GLOB OAC_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_harness STATIC ${OAC_HARNESS_SOURCES})
target_link_libraries(oac_harness PUBLIC oac_sim oac_core yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
