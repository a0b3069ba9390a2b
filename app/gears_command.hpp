// `rstation gears`: the gear loops BuildGM extracted (carrier, joints, coefficients) and the
// coupling from the actuated coordinates to the main joints.
#pragma once

#include "app/commands.hpp"

#include <iosfwd>

namespace rs::app {

/// `rstation gears SCENE [--set M=L]... [--json]`: for each gear loop its mesh, gears, carrier
/// and the joints with their coefficients of k·q = const, then the coupling matrix
/// q̇_main = C q̇_u at the assembly configuration and whether the actuated set determines the motion.
int runGears(const SceneOptions& options, std::ostream& out, std::ostream& err);

}  // namespace rs::app
