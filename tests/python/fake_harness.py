"""The harness's side of the external strategy protocol (docs/strategies.md),
for testing the Python examples without oacbench: starts a strategy, reads
its hello, sends begin_trial / observe / outcome / end_trial and reads its
answers, each within a time limit, and checks every line it gets against
the protocol as the harness does."""

import json
import math
import os
import select
import subprocess
import sys

import cv2
import numpy as np


class ProtocolError(AssertionError):
    pass


class FakeHarness:
    def __init__(self, argv, cwd, timeout_s=30.0):
        self.timeout_s = timeout_s
        self.stderr_path = os.path.join(cwd, "strategy_stderr.log")
        self._stderr = open(self.stderr_path, "w")
        self.proc = subprocess.Popen(argv, cwd=cwd, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=self._stderr, text=True, bufsize=1)
        self.hello = self._read("hello")
        if self.hello.get("protocol") != 1:
            raise ProtocolError(f"hello speaks protocol {self.hello.get('protocol')!r}, not 1")
        for key in ("name", "version"):
            if not isinstance(self.hello.get(key), str) or not self.hello[key]:
                raise ProtocolError(f"hello has no {key}: {self.hello}")

    def _read(self, expected_type):
        ready, _, _ = select.select([self.proc.stdout], [], [], self.timeout_s)
        if not ready:
            raise ProtocolError(f"no {expected_type} within {self.timeout_s} s")
        line = self.proc.stdout.readline()
        if not line:
            raise ProtocolError(f"the strategy closed its stdout (exit {self.proc.poll()}); stderr: {self.stderr()}")
        # NaN and Infinity are not JSON: refuse them as the harness does.
        message = json.loads(line, parse_constant=lambda c: (_ for _ in ()).throw(ProtocolError(f"{c} in {line}")))
        if message.get("type") != expected_type:
            raise ProtocolError(f"expected a {expected_type} line, got {line!r}")
        return message

    def send(self, message):
        self.proc.stdin.write(json.dumps(message) + "\n")
        self.proc.stdin.flush()

    def begin_trial(self, trial, seed):
        self.send({"type": "begin_trial", "trial": trial, "seed": seed})

    def observe(self, message):
        self.send(dict(message, type="observe"))
        answer = self._read("propose")
        if not isinstance(answer.get("grasps"), list):
            raise ProtocolError(f"propose without a grasps list: {answer}")
        for k, g in enumerate(answer["grasps"]):
            check_grasp(g, f"grasps[{k}]")
        return answer["grasps"]

    def outcome(self, message):
        self.send(dict(message, type="outcome"))

    def end_trial(self, trial):
        self.send({"type": "end_trial", "trial": trial})

    def close(self):
        """Closes the strategy's stdin, as at a run's end; its exit code."""
        self.proc.stdin.close()
        try:
            code = self.proc.wait(timeout=self.timeout_s)
        finally:
            if self.proc.poll() is None:
                self.proc.kill()
            self.proc.stdout.close()
            self._stderr.close()
        return code

    def stderr(self):
        if not self._stderr.closed:
            self._stderr.flush()
        with open(self.stderr_path) as f:
            return f.read()


def check_grasp(g, where):
    """A grasp of a propose answer, as the protocol has it: the required keys
    with values of their types (shape), no unknown key."""
    known = {"position", "rotation", "grasp_type", "opening", "approach_distance", "target_point", "target_radius",
             "score", "label"}
    if not isinstance(g, dict):
        raise ProtocolError(f"{where}: not an object")
    if set(g) - known:
        raise ProtocolError(f"{where}: unknown keys {sorted(set(g) - known)}")

    def number(v):
        return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)

    def vector3(v):
        return isinstance(v, list) and len(v) == 3 and all(number(x) for x in v)

    if not vector3(g.get("position")):
        raise ProtocolError(f"{where}.position: {g.get('position')!r}")
    rotation = g.get("rotation")
    if not (isinstance(rotation, list) and len(rotation) == 3 and all(vector3(r) for r in rotation)):
        raise ProtocolError(f"{where}.rotation: {rotation!r}")
    if g.get("grasp_type") not in ("closing", "opening"):
        raise ProtocolError(f"{where}.grasp_type: {g.get('grasp_type')!r}")
    if not number(g.get("opening")):
        raise ProtocolError(f"{where}.opening: {g.get('opening')!r}")
    for key in ("approach_distance", "target_radius", "score"):
        if key in g and not number(g[key]):
            raise ProtocolError(f"{where}.{key}: {g[key]!r}")
    if "target_point" in g and not vector3(g["target_point"]):
        raise ProtocolError(f"{where}.target_point: {g['target_point']!r}")
    if "label" in g and not isinstance(g["label"], str):
        raise ProtocolError(f"{where}.label: {g['label']!r}")


def is_rotation(R, tolerance=1e-6):
    R = np.asarray(R, dtype=np.float64)
    return np.abs(R.T @ R - np.eye(3)).max() < tolerance and np.linalg.det(R) > 0


# ---------------------------------------------------------------------------
# A stereo pair drawn by ray casting, with a known answer: a textured floor
# and a textured box standing on it, seen by the cell's stereo rig.

FLOOR_Z = -0.25


def look_at_rotation(position, target):
    """R_base_cam of a camera at `position` looking at `target` (OpenCV axes:
    z forward, x right, y down; the image's up is the base frame's +z)."""
    z = np.asarray(target, float) - np.asarray(position, float)
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return np.column_stack([x, y, z])


def _texture(a, b, cell, salt):
    """A speckle texture: grey levels from a hash of the (a, b) cell."""
    ia = np.floor(a / cell).astype(np.int64)
    ib = np.floor(b / cell).astype(np.int64)
    h = (ia * 73856093) ^ (ib * 19349663) ^ salt
    h = (h ^ (h >> 13)) * 1274126177
    return ((h >> 7) & 0xFF).astype(np.float64) / 255.0


def render_view(K, R_base_cam, t_base_cam, size, box):
    w, h = size
    u, v = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
    d_cam = np.stack([(u - K[0, 2]) / K[0, 0], (v - K[1, 2]) / K[1, 1], np.ones_like(u)], -1)
    d = d_cam @ R_base_cam.T
    o = np.asarray(t_base_cam, float)
    img = np.zeros((h, w, 3), np.float64)

    # The floor.
    t_floor = (FLOOR_Z - o[2]) / d[..., 2]
    hit_floor = t_floor > 0
    p = o + d * t_floor[..., None]
    floor_grey = 0.25 + 0.35 * _texture(p[..., 0], p[..., 1], 0.003, 17)
    img[...] = (floor_grey[..., None] * np.array([0.9, 0.85, 0.8]))[...]
    img[~hit_floor] = 0.1

    # The box: slabs in its own frame (yaw about z, standing on the floor).
    c, s = np.cos(box["yaw"]), np.sin(box["yaw"])
    R_box = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    centre = np.array([box["x"], box["y"], FLOOR_Z + box["size"][2] / 2])
    half = np.array(box["size"]) / 2
    ob = (o - centre) @ R_box
    db = d @ R_box
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (-half - ob) / db
        t2 = (half - ob) / db
    t_near = np.nanmax(np.minimum(t1, t2), axis=-1)
    t_far = np.nanmin(np.maximum(t1, t2), axis=-1)
    hit_box = (t_near <= t_far) & (t_near > 0) & (~hit_floor | (t_near < t_floor))
    q = ob + db * t_near[..., None]  # box frame
    # Which face: the coordinate at its half extent.
    on_top = np.abs(q[..., 2] - half[2]) < 1e-6
    on_x = np.abs(np.abs(q[..., 0]) - half[0]) < 1e-6
    tex = np.where(on_top, _texture(q[..., 0], q[..., 1], 0.004, 5),
                   np.where(on_x, _texture(q[..., 1], q[..., 2], 0.004, 7), _texture(q[..., 0], q[..., 2], 0.004, 9)))
    shade = np.where(on_top, 1.0, np.where(on_x, 0.75, 0.6))
    box_colour = (0.35 + 0.5 * tex)[..., None] * shade[..., None] * np.array([0.1, 0.75, 0.95])
    img[hit_box] = box_colour[hit_box]
    return np.clip(img * 255, 0, 255).astype(np.uint8)


def write_scene(folder, box, size=(1024, 768), fovy_deg=32.9177438, baseline=0.12,
                camera=(1.05, -0.30, 0.45), look_at=(0.45, 0.0, -0.22)):
    """left.png, right.png and calibration.yaml of the box scene in
    `folder`, as the harness writes them for an observe; returns their paths."""
    w, h = size
    f = (h / 2) / np.tan(np.deg2rad(fovy_deg) / 2)
    K = np.array([[f, 0, (w - 1) / 2], [0, f, (h - 1) / 2], [0, 0, 1]])
    R = look_at_rotation(camera, look_at)
    t_left = np.asarray(camera, float) - R[:, 0] * baseline / 2
    t_right = np.asarray(camera, float) + R[:, 0] * baseline / 2
    files = {"left": os.path.join(folder, "left.png"), "right": os.path.join(folder, "right.png"),
             "calibration": os.path.join(folder, "calibration.yaml")}
    cv2.imwrite(files["left"], cv2.cvtColor(render_view(K, R, t_left, size, box), cv2.COLOR_RGB2BGR))
    cv2.imwrite(files["right"], cv2.cvtColor(render_view(K, R, t_right, size, box), cv2.COLOR_RGB2BGR))
    fs = cv2.FileStorage(files["calibration"], cv2.FILE_STORAGE_WRITE)
    fs.write("image_width", w)
    fs.write("image_height", h)
    fs.write("K1", K)
    fs.write("D1", np.zeros((1, 5)))
    fs.write("K2", K)
    fs.write("D2", np.zeros((1, 5)))
    fs.write("R", np.eye(3))
    fs.write("T", np.array([[-baseline], [0.0], [0.0]]))
    fs.write("baseline", baseline)
    fs.write("R_base_left", R)
    fs.write("t_base_left", t_left.reshape(3, 1))
    fs.write("R_base_right", R)
    fs.write("t_base_right", t_right.reshape(3, 1))
    fs.write("fovy_deg", fovy_deg)
    fs.release()
    pose = {"position": list(map(float, t_left)), "rotation": R.tolist()}
    return files, pose


def observe_message(trial, cycle, files, camera_pose, batch=0, earlier=()):
    message = {"trial": trial, "cycle": cycle, "batch": batch, "files": files, "image_time": 1.0,
               "robot": {"joints": [0.0] * 6, "tcp": {"position": [0.3, 0.0, 0.4], "rotation": np.eye(3).tolist()},
                         "gripper_opening": 0.068, "ft": [0.0] * 6},
               "earlier": list(earlier)}
    if camera_pose is not None:  # a strategy blind to the scene gets no images and no camera
        message["camera_pose"] = camera_pose
    return message
