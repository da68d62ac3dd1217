#pragma once
// The registry entries of the tree's strategies, one function per file
// (registry.cpp puts them into one table).
#include "strategies/registry.hpp"

namespace oac::strategies {

StrategyEntry reflex_strategy_entry();       // reflex.cpp: [A] and the thesis's EGAs from the stereo pair
StrategyEntry random_strategy_entry();       // random.cpp: the thesis §7.2 baseline
StrategyEntry circle_brim_strategy_entry();  // circle_brim.cpp: [B]'s 3D circles and the brim grasp
StrategyEntry box_faces_strategy_entry();    // box_faces.cpp: [C]'s camera path and box-face grasps
StrategyEntry oracle_strategy_entry();       // oracle.cpp: grasps from the true object poses (an oracle mode)
StrategyEntry external_strategy_entry();     // external.cpp: a process speaking docs/strategies.md's protocol
StrategyEntry grasps_file_strategy_entry();  // grasps_file.cpp: saved grasps per scene, trial and cycle

}  // namespace oac::strategies
