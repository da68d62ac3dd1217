file(GLOB OAC_ROBOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_robot STATIC ${OAC_ROBOT_SOURCES})
target_link_libraries(oac_robot PUBLIC oac_core mujoco::mujoco Eigen3::Eigen PRIVATE oac_sim)

# Collision checking (FCL) and motion planning (OMPL), Debian's libfcl-dev 0.7
# and libompl-dev 1.5.
find_package(fcl 0.7 REQUIRED)
find_package(ompl 1.5 REQUIRED)
# Debian's omplConfig.cmake lists Boost and ODE development symlinks
# (libboost_serialization.so, ...) that only the -dev packages of those
# libraries ship; libompl.so records its own runtime dependencies, so linking
# the library alone is enough and needs nothing more installed.
find_library(OAC_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIRS} REQUIRED)
target_include_directories(oac_robot SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(oac_robot PRIVATE fcl ${OAC_OMPL_LIBRARY})
