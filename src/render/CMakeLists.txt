file(GLOB OAC_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_render STATIC ${OAC_RENDER_SOURCES})
target_include_directories(oac_render PUBLIC ${OSMESA_INCLUDE_DIR})
# Render draws a MuJoCo model it is given; it needs none of sim's own code.
target_link_libraries(oac_render PUBLIC mujoco::mujoco ${OpenCV_LIBS} ${OSMESA_LIBRARY} Threads::Threads)
