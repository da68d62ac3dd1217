#pragma once
// Boredom with a held object ([G] §4.1 process F: "Like babies, it, however,
// rather likes to hold on to a grasped entity. After some longer time it might
// however 'get bored' and then it releases the object"), read through [G] §5's
// definitions, which name what makes an agent bored: "they are getting bored
// and stop repeating actions for which a predictable outcome is again and
// again obtained".
//
// The OAC is "move the arm with the object held" (process D). Each move's
// outcome is how the primitives near the body moved; the body image predicts
// it, so its Unpredictability P is the share of those moving primitives that
// no body point predicted (embodiment::FrameUpdate::unpredictability).
// - P < Φ_S: the move went as predicted (success, box line 23), and B, the
//   count of moves one after the other ([G]'s box, line 20), grows.
// - P >= Φ_S: surprise (line 28). The tool still joining the body image is
//   such a surprise: the held object is still telling something new, so the
//   count starts again ([G] §5: "Humans keep on trying when an attempted OAC
//   keeps on leading to an unpredictable outcome").
// - Another OAC performed in between (a push, triggered by novelty) resets B
//   (box lines 17-18).
// - Bored when B reaches Φ_B ("B large", box line 4): the object is released.
// docs/embodiment.md gives the numbers and where this differs from [G].
#include <string>

namespace oac::embodiment {

struct BoredomParams {
  // Φ_S: the largest share of unpredicted moving primitives near the body for
  // which a move counts as predicted. Not 0: some primitives near the TCP
  // move otherwise (the forearm, reconstruction scatter) and are never body.
  double success_threshold = 0.25;
  // Φ_B on B: predicted moves in a row after which the robot is bored.
  int boredom_threshold = 5;
};

// What one move did to the boredom, and why.
struct BoredomStep {
  double unpredictability = 0;  // P of the move
  bool observed = false;        // something near the body moved (else the move tells nothing either way)
  bool predicted = false;       // observed and P < Φ_S
  int b = 0;                    // B after the move
  bool bored = false;           // B >= Φ_B after the move
  std::string reason;           // "predicted", "surprise", "nothing observed"
};

class Boredom {
 public:
  explicit Boredom(BoredomParams p = {}) : params_(p) {}

  // One performance of the holding move: its P, and whether anything near the
  // body moved at all (moving_near_body > 0).
  BoredomStep after_move(double unpredictability, bool observed);
  // Another OAC was performed (box lines 17-18): B = 0.
  void other_oac() { b_ = 0; }

  int b() const { return b_; }
  bool bored() const { return b_ >= params_.boredom_threshold; }
  const BoredomParams& params() const { return params_; }

 private:
  BoredomParams params_;
  int b_ = 0;
};

}  // namespace oac::embodiment
