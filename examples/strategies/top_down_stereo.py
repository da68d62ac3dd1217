#!/usr/bin/env python3
"""Top-down grasps from the stereo pair alone.

What it sees: the left and right images and the calibration, nothing else.
What it does, each cycle:
  1. rectifies the pair (cv2.stereoRectify) and matches it (cv2.StereoSGBM),
  2. reprojects the disparities to 3D and takes them to the robot base frame,
  3. finds the support surface (the floor or a table) as the dominant
     near-horizontal plane of the cloud (RANSAC) and keeps what stands on it,
  4. clusters those points by their footprint on the support (connected
     cells of a 4 mm grid),
  5. proposes, for each cluster narrow enough for the PG70, closing grasps
     from above: the TCP over the cluster, Z_TCP pointing down, the closing
     axis along the cluster's narrow horizontal extent, the fingers opened a
     little wider than that extent (at most 0.068 m) and reaching down into
     the object's upper part. Ranked by how well the object fits the hand.

Run by oacbench as `strategy: {external: [/usr/bin/python3, top_down_stereo.py]}`
(docs/strategies.md). `top_down_stereo.py --images LEFT RIGHT CALIBRATION`
prints the grasps for one pair, for trying it outside a run.
"""

import sys

import cv2
import numpy as np

import oacstrategy as oac

# The objects' workspace of the cell in the robot base frame (m; sim::CellLayout),
# with room for objects standing on its floor.
WORKSPACE_MIN = np.array([0.15, -0.75, -0.30])
WORKSPACE_MAX = np.array([0.85, 0.75, 0.40])

MIN_DEPTH, MAX_DEPTH = 0.55, 2.5  # m along the left camera's optical axis
DOWNSCALE = 2             # matched at half size, as the harness's own dense stereo
SGBM_BLOCK = 5            # px at the matched scale
MIN_TEXTURE = 4.0         # grey-level std over 7x7 below which a pixel has nothing to match
MAX_DISPARITY_GRADIENT = 0.5  # px/px: steeper is a depth edge, its points float ("mixed pixels")

PLANE_TOLERANCE = 0.006   # m: RANSAC inlier distance to the support plane
MIN_HEIGHT = 0.012        # m above the support: lower is the support (and its noise)
CELL = 0.004              # m: the footprint grid
MIN_CLUSTER_POINTS = 150
MIN_CLUSTER_CELLS = 25

TIP_BELOW_TCP = 0.018     # m: the PG70's finger ends ahead of the TCP (docs/models.md)
FINGER_LENGTH = 0.060     # m
FLOOR_CLEARANCE = 0.010   # m: the finger ends stay this far above the support
GRIP_DEPTH = 0.030        # m: how far below the object's top the finger ends go (at most)
OPENING_MARGIN = 0.020    # m: opened this much wider than the narrow extent
GRASPABLE = oac.MAX_OPENING - 0.004  # m: narrow extents up to this fit between the open fingers (stereo sees objects 5-8 mm too wide, docs/boxes.md)


def rectified_cloud(left, right, cal):
    """The pair's dense-stereo points (Nx3, base frame) and their pixels."""
    s = DOWNSCALE
    size = (left.shape[1] // s, left.shape[0] // s)
    left_small = cv2.resize(left, size, interpolation=cv2.INTER_AREA)
    right_small = cv2.resize(right, size, interpolation=cv2.INTER_AREA)

    def scaled(K):
        k = K.copy()
        k[0, 0] /= s
        k[1, 1] /= s
        k[0, 2] = (K[0, 2] + 0.5) / s - 0.5  # OpenCV's pixel centres at integers
        k[1, 2] = (K[1, 2] + 0.5) / s - 0.5
        return k

    K1, K2 = scaled(cal.K1), scaled(cal.K2)
    R1, R2, P1, P2, Q, _, _ = cv2.stereoRectify(K1, cal.D1, K2, cal.D2, size, cal.R, cal.T,
                                                flags=cv2.CALIB_ZERO_DISPARITY, alpha=0)
    m1x, m1y = cv2.initUndistortRectifyMap(K1, cal.D1, R1, P1, size, cv2.CV_32FC1)
    m2x, m2y = cv2.initUndistortRectifyMap(K2, cal.D2, R2, P2, size, cv2.CV_32FC1)
    left_rect = cv2.remap(left_small, m1x, m1y, cv2.INTER_LINEAR)
    right_rect = cv2.remap(right_small, m2x, m2y, cv2.INTER_LINEAR)

    # The disparity range from the depth range searched, d = f B / Z: the
    # harness's dense stereo's 0.55 ... 2.5 m (docs/boxes.md, "Dense stereo").
    # A wider range costs more than time: SGBM leaves the left
    # minDisparity + numDisparities columns without a match.
    near, far = MIN_DEPTH, MAX_DEPTH
    f = P1[0, 0]
    baseline = abs(P2[0, 3]) / P2[0, 0]
    min_disparity = int(np.floor(f * baseline / far))
    num_disparities = int(np.ceil((f * baseline / near - min_disparity) / 16.0)) * 16
    area = SGBM_BLOCK * SGBM_BLOCK
    sgbm = cv2.StereoSGBM_create(minDisparity=min_disparity, numDisparities=num_disparities, blockSize=SGBM_BLOCK,
                                 P1=8 * 3 * area, P2=32 * 3 * area, disp12MaxDiff=1, preFilterCap=63,
                                 uniquenessRatio=10, speckleWindowSize=100, speckleRange=2)
    disparity = sgbm.compute(left_rect, right_rect).astype(np.float32) / 16.0

    valid = disparity > max(min_disparity, 0)
    # Depth edges: SGBM ramps over them; drop pixels where it changes fast or a neighbour is missing.
    gu = np.zeros_like(disparity)
    gv = np.zeros_like(disparity)
    gu[:, 1:-1] = 0.5 * (disparity[:, 2:] - disparity[:, :-2])
    gv[1:-1, :] = 0.5 * (disparity[2:, :] - disparity[:-2, :])
    neighbours = cv2.erode(valid.astype(np.uint8), np.ones((3, 3), np.uint8)) > 0
    keep = valid & neighbours & (np.abs(gu) <= MAX_DISPARITY_GRADIENT) & (np.abs(gv) <= MAX_DISPARITY_GRADIENT)
    # Untextured pixels: SGBM only guesses their disparity from around them.
    grey = cv2.cvtColor(left_rect, cv2.COLOR_BGR2GRAY).astype(np.float32)
    mean = cv2.blur(grey, (7, 7))
    variance = cv2.blur(grey * grey, (7, 7)) - mean * mean
    keep &= variance >= MIN_TEXTURE ** 2

    points_rect = cv2.reprojectImageTo3D(disparity, Q)[keep].astype(np.float64)
    # The rectified left camera shares the left camera's centre: R1^T back to it, then to the base frame.
    points = cal.left_to_base(points_rect @ R1)
    inside = np.all((points >= WORKSPACE_MIN) & (points <= WORKSPACE_MAX), axis=1)
    return points[inside]


def support_plane(points, rng):
    """The dominant near-horizontal plane (n, d with n.p + d = 0, n up) by RANSAC."""
    best_count, best = -1, None
    n_points = len(points)
    for _ in range(300):
        sample = points[rng.choice(n_points, 3, replace=False)]
        n = np.cross(sample[1] - sample[0], sample[2] - sample[0])
        norm = np.linalg.norm(n)
        if norm < 1e-9:
            continue
        n /= norm
        if n[2] < 0:
            n = -n
        if n[2] < 0.95:  # a support is near horizontal (within 18 deg)
            continue
        d = -n @ sample[0]
        count = int(np.count_nonzero(np.abs(points @ n + d) < PLANE_TOLERANCE))
        if count > best_count:
            best_count, best = count, (n, d)
    if best is None:
        return None
    # Refine on the inliers (least squares: the smallest principal axis).
    n, d = best
    inliers = points[np.abs(points @ n + d) < PLANE_TOLERANCE]
    centre = inliers.mean(axis=0)
    _, _, vt = np.linalg.svd(inliers - centre, full_matrices=False)
    n = vt[2] if vt[2][2] > 0 else -vt[2]
    return n, -n @ centre


def clusters_on_support(points, plane):
    """The points standing on the support, split by their footprint; each
    cluster with its heights above the support."""
    n, d = plane
    height = points @ n + d
    above = (height > MIN_HEIGHT) & (height < 0.40)
    pts, h = points[above], height[above]
    if len(pts) < MIN_CLUSTER_POINTS:
        return []
    origin = pts[:, :2].min(axis=0)
    cells = np.floor((pts[:, :2] - origin) / CELL).astype(np.int64)
    shape = tuple(cells.max(axis=0) + 1)
    counts = np.zeros(shape, np.int32)
    np.add.at(counts, (cells[:, 0], cells[:, 1]), 1)
    # A cell with a single point is mostly noise; the closing joins an object's cells over small gaps.
    occupied = (counts >= 2).astype(np.uint8)
    occupied = cv2.morphologyEx(occupied, cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8))
    n_labels, labels = cv2.connectedComponents(occupied, connectivity=8)
    point_label = labels[cells[:, 0], cells[:, 1]]
    out = []
    for k in range(1, n_labels):
        member = point_label == k
        n_cells = int(np.count_nonzero((labels == k) & (counts > 0)))
        if np.count_nonzero(member) < MIN_CLUSTER_POINTS or n_cells < MIN_CLUSTER_CELLS:
            continue
        out.append((pts[member], h[member]))
    return out


def top_down_grasps(points, heights, plane):
    """Closing grasps from above on one cluster, best first, and the
    cluster's narrow extent (m) where the fingers would hold it."""
    n, d = plane
    top = float(np.percentile(heights, 97))  # m above the support
    # The finger ends reach GRIP_DEPTH below the top, at most half the
    # object's height, and never closer to the support than FLOOR_CLEARANCE.
    tip_height = max(top - min(GRIP_DEPTH, 0.5 * top), FLOOR_CLEARANCE)
    # The object's extent where the fingers hold it: the smallest rectangle
    # around its points in that band, seen from above (a bottle is held by
    # its neck, a box by its upper part).
    band = points[heights >= tip_height][:, :2].astype(np.float32)
    if len(band) < 20:
        return [], float("inf")
    (cx, cy), (w, h), angle_deg = cv2.minAreaRect(band)
    angle = np.deg2rad(angle_deg)
    side_w = np.array([np.cos(angle), np.sin(angle)])  # the rectangle's axis along its width w
    narrow_axis, narrow, long = (side_w, w, h) if w <= h else (np.array([-side_w[1], side_w[0]]), h, w)
    narrow, long = float(narrow), float(long)
    if narrow > GRASPABLE:
        return [], narrow
    opening = min(oac.MAX_OPENING, narrow + OPENING_MARGIN)

    z_axis = -n  # down, against the support's normal
    x_axis = np.array([narrow_axis[0], narrow_axis[1], 0.0])
    x_axis -= z_axis * (x_axis @ z_axis)
    x_axis /= np.linalg.norm(x_axis)
    # The point of the support plane under the rectangle's centre.
    base = np.array([cx, cy, -(n[0] * cx + n[1] * cy + d) / n[2]])
    # The fit: the more room the open fingers leave around the object, the
    # surer the grasp; a low object leaves little to hold.
    fit = (1.0 - narrow / oac.MAX_OPENING) * min(1.0, top / 0.04)
    grasps = []
    # Variants: the grasp turned by 180 deg about Z is the same for the
    # PG70's symmetric fingers but another arm configuration; a shallower
    # grip in case the deeper one is in collision or out of reach.
    for depth_share, turn, label, factor in ((1.0, 0.0, "top", 1.0), (1.0, np.pi, "top_turned", 0.99),
                                             (0.6, 0.0, "top_shallow", 0.9)):
        xa = np.cos(turn) * x_axis + np.sin(turn) * np.cross(z_axis, x_axis)
        R = np.column_stack([xa, np.cross(z_axis, xa), z_axis])
        tip = top - (top - tip_height) * depth_share
        tcp = base + n * (tip + TIP_BELOW_TCP)
        grasps.append(oac.grasp(tcp, R, grasp_type="closing", opening=opening, score=round(fit * factor, 6),
                                label=label, target_point=base + n * (0.5 * top),
                                target_radius=0.5 * long + 0.02))
    return grasps, narrow


def propose_from_images(left, right, cal, rng):
    points = rectified_cloud(left, right, cal)
    if len(points) < 500:
        return []
    plane = support_plane(points, rng)
    if plane is None:
        return []
    candidates = []
    for pts, h in clusters_on_support(points, plane):
        grasps, _ = top_down_grasps(pts, h, plane)
        candidates.extend(grasps)
    # Ranked by score; Python's sort is stable, so ties keep the clusters' order.
    candidates.sort(key=lambda g: -g["score"])
    return candidates


class TopDownStereo(oac.Strategy):
    name, version = "top_down_stereo", "1"

    def begin_trial(self, trial, seed):
        # RANSAC's samples: from the trial's seed, so a trial repeats exactly.
        self.rng = np.random.default_rng(seed)

    def propose(self, obs):
        if obs.batch > 0:
            return []  # every grasp this strategy has for the scene was in batch 0
        grasps = propose_from_images(obs.left, obs.right, obs.calibration, self.rng)
        oac.log(f"trial {obs.trial} cycle {obs.cycle}: {len(grasps)} grasps")
        return grasps


def main(argv):
    if len(argv) == 5 and argv[1] == "--images":
        left, right = cv2.imread(argv[2], cv2.IMREAD_COLOR), cv2.imread(argv[3], cv2.IMREAD_COLOR)
        for g in propose_from_images(left, right, oac.Calibration(argv[4]), np.random.default_rng(0)):
            print(g)
        return 0
    oac.run(TopDownStereo())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
