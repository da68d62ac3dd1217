# Results that outlive a run: the SQLite results database, shard merging,
# metric baselines and the statistics of `compare` (docs/results-db.md,
# docs/cluster.md, docs/compare.md).
find_package(SQLite3 REQUIRED)
file(GLOB OAC_RESULTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_results STATIC ${OAC_RESULTS_SOURCES})
target_link_libraries(oac_results PUBLIC oac_harness SQLite::SQLite3 PRIVATE oac_core mujoco::mujoco)
