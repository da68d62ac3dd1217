#!/usr/bin/env python3
"""Random grasps, as the thesis's baseline (§7.2) draws them: TCP positions
uniform in the box X [200, 700] Y [-700, 700] Z [-300, 0] mm of the robot
frame, orientation uniform on SO(3), most grasps closing. Blind to the scene.

Its randomness comes from begin_trial's seed alone, so the same run gives
the same grasps, trial by trial, whatever --jobs and --shard. (The numbers
differ from the built-in `random` strategy's: another generator.)"""

import numpy as np

import oacstrategy as oac

BOX_MIN = np.array([0.200, -0.700, -0.300])  # m, thesis §7.2
BOX_MAX = np.array([0.700, 0.700, 0.000])
CLOSING_SHARE = 0.8   # "the majority of grasps is performed by closing fingers"
BATCH = 200           # grasps per answer; the cycle asks again when none was executable


def rotation_of(q):
    """The rotation matrix of a unit quaternion (w, x, y, z)."""
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


class RandomGrasps(oac.Strategy):
    name, version = "random_grasps", "1"

    def begin_trial(self, trial, seed):
        self.rng = np.random.default_rng(seed)

    def propose(self, obs):
        grasps = []
        for _ in range(BATCH):
            position = self.rng.uniform(BOX_MIN, BOX_MAX)
            # Shoemake's uniform random unit quaternion.
            u1, u2, u3 = self.rng.uniform(size=3)
            q = np.array([np.sqrt(u1) * np.cos(2 * np.pi * u3), np.sqrt(1 - u1) * np.sin(2 * np.pi * u2),
                          np.sqrt(1 - u1) * np.cos(2 * np.pi * u2), np.sqrt(u1) * np.sin(2 * np.pi * u3)])
            closing = self.rng.uniform() < CLOSING_SHARE
            grasps.append(oac.grasp(position, rotation_of(q / np.linalg.norm(q)),
                                    grasp_type="closing" if closing else "opening",
                                    opening=oac.MAX_OPENING if closing else 0.0, label="random"))
        return grasps


if __name__ == "__main__":
    oac.run(RandomGrasps())
