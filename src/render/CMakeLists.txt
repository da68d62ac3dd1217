file(GLOB OAC_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_render STATIC ${OAC_RENDER_SOURCES})
target_include_directories(oac_render PUBLIC ${OSMESA_INCLUDE_DIR})
target_link_libraries(oac_render PUBLIC oac_sim ${OpenCV_LIBS} ${OSMESA_LIBRARY} Threads::Threads)
