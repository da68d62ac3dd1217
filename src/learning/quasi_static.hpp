#pragma once
// The analytic reference: quasi-static pushing with an ellipsoidal limit
// surface (Lee and Cutkosky 1991; Lynch, Maekawa and Tanie 1992), from the
// object's actual support loads. The limit surface H(f) = (fx² + fy²)/f_max² +
// m²/m_max² = 1 has f_max = μ ΣN_i and m_max = μ ΣN_i |r_i - r_cof| about the
// centre of friction r_cof = ΣN_i r_i / ΣN_i; with c = m_max / f_max, a pusher
// velocity inside the motion cone sticks (Lynch's closed form) and one outside
// slides along the cone's edge. The finger's straight push is integrated in
// small steps, the contact point following the finger disc.
#include <vector>

#include "learning/poking_world.hpp"

namespace oac::learning {

struct QuasiStaticSetup {
  const Shape* shape = nullptr;
  std::vector<SupportLoad> supports;        // object frame, normal loads (N)
  double finger_friction = 0.3;             // μ_c between finger and object
  double finger_radius = 0.01;
  double approach = 0.005;
  double push_length = 0.03;
  double step = 0.00025;                    // m of finger travel per integration step
};

Outcome quasi_static_poke(const QuasiStaticSetup& setup, const Poke& poke);

}  // namespace oac::learning
