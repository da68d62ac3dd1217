"""The oacbench external strategy protocol, version 1, for strategies in Python.

docs/strategies.md describes the protocol: JSON objects, one a line, on stdin
(harness -> strategy) and stdout (strategy -> harness). This module plays the
strategy's side so that a strategy is a class with a `propose` method:

    import oacstrategy as oac

    class Still(oac.Strategy):
        name, version = "still", "1"

        def propose(self, obs):
            return [oac.grasp(position=[0.45, 0.0, -0.20], rotation=oac.TOP_DOWN)]

    oac.run(Still())

Uses only Python 3's standard library, NumPy and OpenCV (Debian's python3,
python3-numpy and python3-opencv). Write diagnostics to stderr (the harness
keeps it in the run folder); stdout carries the protocol alone.
"""

import json
import math
import sys

import cv2
import numpy as np

PROTOCOL = 1

# Z_TCP (the approach, the fingers' direction) pointing down, X_TCP (the
# closing axis) along the base frame's x: the columns of the TCP rotation.
TOP_DOWN = np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])



def top_down(angle):
    """The TCP rotation of a grasp from above: Z_TCP down, X_TCP (the
    closing axis) at `angle` (rad) from the base frame's x in its xy plane."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, s, 0.0], [s, -c, 0.0], [0.0, 0.0, -1.0]])


# The PG70's largest finger distance (m): twice its 34 mm jaw stroke.
MAX_OPENING = 0.068


class Calibration:
    """calibration.yaml as render::save_calibration writes it (OpenCV
    FileStorage): intrinsics K1, K2 and distortion D1, D2 of the left and
    right camera, x_right = R x_left + T, each camera's pose in the robot base
    frame (p_base = R_base_cam p_cam + t_base_cam; OpenCV camera axes: x
    right, y down, z forward) and the image size."""

    def __init__(self, path):
        fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)
        if not fs.isOpened():
            raise RuntimeError(f"cannot read calibration file {path}")

        def matrix(key, shape):
            m = fs.getNode(key).mat()
            if m is None or m.size != shape[0] * shape[1]:
                raise RuntimeError(f"{path}: calibration key '{key}' missing or not {shape[0]}x{shape[1]}")
            return m.astype(np.float64).reshape(shape)

        self.image_size = (int(fs.getNode("image_width").real()), int(fs.getNode("image_height").real()))
        self.K1, self.D1 = matrix("K1", (3, 3)), matrix("D1", (1, 5))
        self.K2, self.D2 = matrix("K2", (3, 3)), matrix("D2", (1, 5))
        self.R, self.T = matrix("R", (3, 3)), matrix("T", (3, 1))
        self.R_base_left, self.t_base_left = matrix("R_base_left", (3, 3)), matrix("t_base_left", (3, 1)).ravel()
        self.R_base_right, self.t_base_right = matrix("R_base_right", (3, 3)), matrix("t_base_right", (3, 1)).ravel()
        fs.release()

    def left_to_base(self, points_cam):
        """Nx3 points in the left camera's frame -> the robot base frame."""
        return points_cam @ self.R_base_left.T + self.t_base_left


def pose(message):
    """A {"position", "rotation"} object of a message as a 4x4 matrix."""
    T = np.eye(4)
    T[:3, :3] = np.array(message["rotation"], dtype=np.float64)
    T[:3, 3] = np.array(message["position"], dtype=np.float64)
    return T


class Observation:
    """One `observe` message. The images and the calibration are read from
    their files when first asked for."""

    def __init__(self, message):
        self.message = message
        self.trial = message["trial"]
        self.cycle = message["cycle"]
        # 0 at the cycle's start; k > 0 when none of the cycle's grasps so
        # far was executable: propose others, or [] when there are none.
        self.batch = message.get("batch", 0)
        self.files = message.get("files", {})
        self.image_time = message.get("image_time", 0.0)
        self.camera_pose = pose(message["camera_pose"]) if message.get("camera_pose") else None
        self.robot = message.get("robot", {})
        self.earlier = message.get("earlier", [])  # this trial's attempts so far, as `outcome` messages
        self.oracle = message.get("oracle")        # only in an oracle mode
        self._images = {}
        self._calibration = None

    def image(self, which):
        """"left" or "right": the rendered image, BGR (cv2.imread's order)."""
        if which not in self._images:
            if which not in self.files:
                raise RuntimeError(f"the observation has no '{which}' image (does the strategy see the scene?)")
            img = cv2.imread(self.files[which], cv2.IMREAD_COLOR)
            if img is None:
                raise RuntimeError(f"cannot read image {self.files[which]}")
            self._images[which] = img
        return self._images[which]

    @property
    def left(self):
        return self.image("left")

    @property
    def right(self):
        return self.image("right")

    @property
    def calibration(self):
        if self._calibration is None:
            self._calibration = Calibration(self.files["calibration"])
        return self._calibration


def _numbers(values, count, what):
    out = [float(v) for v in np.asarray(values, dtype=np.float64).ravel()]
    if len(out) != count:
        raise ValueError(f"{what} needs {count} numbers, got {len(out)}")
    if not all(math.isfinite(v) for v in out):
        raise ValueError(f"{what} has a number that is not finite: {out}")
    return out


def grasp(position, rotation, grasp_type="closing", opening=MAX_OPENING, score=None, label=None,
          approach_distance=None, target_point=None, target_radius=None):
    """One grasp of a `propose` answer. position: the TCP in the robot base
    frame (m); rotation: 3x3, its columns X_TCP (the closing axis), Y_TCP,
    Z_TCP (the approach: the fingers point along it); grasp_type "closing"
    (on the object) or "opening" (inside it); opening: the finger distance
    before the grasp (m, 0 ... 0.068)."""
    R = np.asarray(rotation, dtype=np.float64).reshape(3, 3)
    g = {"position": _numbers(position, 3, "position"),
         "rotation": [_numbers(R[r], 3, "rotation row") for r in range(3)],
         "grasp_type": grasp_type,
         "opening": _numbers([opening], 1, "opening")[0]}
    if approach_distance is not None:
        g["approach_distance"] = _numbers([approach_distance], 1, "approach_distance")[0]
    if target_point is not None:
        g["target_point"] = _numbers(target_point, 3, "target_point")
    if target_radius is not None:
        g["target_radius"] = _numbers([target_radius], 1, "target_radius")[0]
    if score is not None:
        g["score"] = _numbers([score], 1, "score")[0]
    if label is not None:
        g["label"] = str(label)
    return g


class Strategy:
    """What a strategy overrides. `propose` is the one it must."""

    name = "python_strategy"
    version = "0"

    def begin_trial(self, trial, seed):
        """A trial begins; `seed` (a 64-bit unsigned integer) is the trial's
        own, the same for the same run seed and trial whatever --jobs and
        --shard: seed the strategy's randomness from it, e.g.
        numpy.random.default_rng(seed)."""

    def propose(self, obs):
        """The ranked grasps (grasp(...) dicts, best first) for an
        Observation; [] for none (more)."""
        raise NotImplementedError

    def outcome(self, message):
        """After every attempt: the `outcome` message (outcome, finger
        distances, F/T peaks)."""

    def end_trial(self, trial):
        """The trial ended."""


def log(*args):
    """A line on stderr, which the harness keeps in the run folder."""
    print(*args, file=sys.stderr, flush=True)


def _send(out, message):
    # allow_nan=False: NaN and Infinity are not JSON; a strategy that computes
    # one fails here, loudly, instead of sending a malformed line.
    out.write(json.dumps(message, allow_nan=False, separators=(",", ":")) + "\n")
    out.flush()


def run(strategy, stdin=None, stdout=None):
    """The strategy's side of the protocol until the harness closes stdin."""
    stdin = stdin or sys.stdin
    stdout = stdout or sys.stdout
    _send(stdout, {"type": "hello", "protocol": PROTOCOL, "name": strategy.name, "version": strategy.version})
    for line in stdin:
        if not line.strip():
            continue
        message = json.loads(line)
        kind = message.get("type")
        if kind == "begin_trial":
            strategy.begin_trial(message["trial"], message["seed"])
        elif kind == "observe":
            grasps = strategy.propose(Observation(message))
            _send(stdout, {"type": "propose", "grasps": list(grasps or [])})
        elif kind == "outcome":
            strategy.outcome(message)
        elif kind == "end_trial":
            strategy.end_trial(message["trial"])
        else:
            log(f"{strategy.name}: ignoring a message of type {kind!r}")
