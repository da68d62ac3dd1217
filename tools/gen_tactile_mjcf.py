#!/usr/bin/env python3
"""Writes the MJCF fragments of the tactile hardware (docs/tactile.md):
the MicroNav tip mesh, the five-sided tactile finger pair for the PG70
(deliverable Fig. 1(a)), the single-element probe of [D]'s calibration and
surface experiments, and the Cartesian mount that carries a tool without the
arm. Run it after changing a dimension here; the outputs are checked in.

    tools/gen_tactile_mjcf.py            # rewrites mjcf/grippers/*tactile* and mjcf/robots/cartesian_mount*
"""
import math
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent / "mjcf"

# [D] §II: the element is 10 x 10 x 1.4 mm; the rubber actuation tip sits on
# its sensing plane. The tip: a 1 mm slab under a spherical dome over the
# inscribed circle; the dome's radius puts the slope at its rim at 0.4 rad,
# beyond which a tilted surface meets the rim instead of the dome (the
# ambiguity [D] §III-A measured at about 0.4 rad; the dome is ours).
HALF = 0.005
PACKAGE = 0.0014
SLAB = 0.0010
RIM_SLOPE = 0.4
DOME_R = HALF / math.sin(RIM_SLOPE)
DOME_H = DOME_R - math.sqrt(DOME_R**2 - HALF**2)
THICK = PACKAGE + SLAB + DOME_H  # how far the apex stands off the finger face
SEGMENTS, RINGS = 32, 10
# The probe's element has the dome (a mesh): MuJoCo 2.2.2 collides a mesh or
# an ellipsoid by its general convex test at about 1 us a pair. On the
# five-sided fingers the inner face's elements have a sphere cap each,
# standing as high (2 mm), which hold a grasped cup as four contacts
# (numeric_sphere_module); the other modules are faces of the finger's shell,
# one box whose rubber stands as high over their sensing planes (module()),
# since every geom cost about 1,000 instructions a step (docs/tactile.md,
# "The module pad"). The Karlsruhe hand's fingertip elements keep a sphere
# cap each (sphere_module).
FINGER_TIP_R = 0.006
TIP_TOP = SLAB + DOME_H  # apex above the sensing plane
# The tactile finger's inertia as MuJoCo 2.2.2 compiled it from its geoms when
# each element still had a package geom (0.3 g, 10 x 10 x 1.4 mm) on the
# finger: mass, centre of mass (x for the positive finger) and principal
# moments, printed with 17 digits so that the compiled model, and with it
# every tactile trajectory, is the same to the bit without those geoms.
FINGER_INERTIA = (
    0.066000000000000017,
    (0.013413592424242426, 1.9250748801234095e-20, 0.032257631515151534),
    (2.2772226688617088e-05, 1.997555007387497e-05, 7.804039104937882e-06),
)


def f(v):
    return f"{v:.6g}"


def tip_mesh():
    verts = []
    for k in range(SEGMENTS):
        a = 2 * math.pi * k / SEGMENTS
        verts.append((HALF * math.cos(a), HALF * math.sin(a), 0.0))
    for r_i in range(RINGS, 0, -1):
        rho = HALF * r_i / RINGS
        z = SLAB + math.sqrt(DOME_R**2 - rho**2) - (DOME_R - DOME_H)
        for k in range(SEGMENTS):
            a = 2 * math.pi * (k + 0.5 * (r_i % 2)) / SEGMENTS
            verts.append((rho * math.cos(a), rho * math.sin(a), z))
    verts.append((0.0, 0.0, SLAB + DOME_H))
    return " ".join(f"{f(x)} {f(y)} {f(z)}" for x, y, z in verts)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


# The element frames of the finger elements, (name, sensing-plane centre in
# the finger body, quaternion w x y z), in the order element() made them.
FINGER_FRAMES = []
# Which geom carries each shared module (name of the text, the geom), filled by module().
FINGER_PADS = []


def axes_quat(x, y, z):
    """The unit quaternion (w, x, y, z) of the rotation whose columns are the
    orthonormal axes x, y, z."""
    m = [[x[i], y[i], z[i]] for i in range(3)]
    t = m[0][0] + m[1][1] + m[2][2]
    if t > 0:
        w = 0.5 * math.sqrt(1 + t)
        q = (w, (m[2][1] - m[1][2]) / (4 * w), (m[0][2] - m[2][0]) / (4 * w), (m[1][0] - m[0][1]) / (4 * w))
    elif m[0][0] >= m[1][1] and m[0][0] >= m[2][2]:
        a = 0.5 * math.sqrt(1 + m[0][0] - m[1][1] - m[2][2])
        q = ((m[2][1] - m[1][2]) / (4 * a), a, (m[0][1] + m[1][0]) / (4 * a), (m[0][2] + m[2][0]) / (4 * a))
    elif m[1][1] >= m[2][2]:
        b = 0.5 * math.sqrt(1 - m[0][0] + m[1][1] - m[2][2])
        q = ((m[0][2] - m[2][0]) / (4 * b), (m[0][1] + m[1][0]) / (4 * b), b, (m[1][2] + m[2][1]) / (4 * b))
    else:
        c = 0.5 * math.sqrt(1 - m[0][0] - m[1][1] + m[2][2])
        q = ((m[1][0] - m[0][1]) / (4 * c), (m[0][2] + m[2][0]) / (4 * c), (m[1][2] + m[2][1]) / (4 * c), c)
    if q[0] < 0:
        q = tuple(-v for v in q)
    n = math.sqrt(sum(v * v for v in q))
    return tuple(v / n for v in q)


def finger_frames():
    """The finger elements' frames as MJCF numerics: 3 numbers for the
    centre of the sensing plane in the finger body, 4 for the orientation
    (x toward N, y toward W, z out), as a site's pos and quat would be."""
    return "".join(
        f'    <numeric name="{name}" size="7" data="{" ".join(repr(v + 0.0) for v in pos + quat)}"/>\n'
        for name, pos, quat in FINGER_FRAMES) + "".join(
        f'    <text name="{name}" data="{geom}"/>\n' for name, geom in FINGER_PADS)


def element(name, centre, out, north, indent, tip="dome"):
    """One element with a tip of its own: the tip (collides; the dome mesh
    on the probe, a sphere cap on the Karlsruhe hand's fingertips), the
    package (drawn only) and a site for the element frame (x toward N, y
    toward W, z out)."""
    west = cross(out, north)
    sensing = tuple(c + PACKAGE * o for c, o in zip(centre, out))
    package = tuple(c + 0.5 * PACKAGE * o for c, o in zip(centre, out))
    axes = " ".join(f(v) for v in north + west)
    p = " " * indent
    if tip == "dome":
        tip_geom = (f'{p}<geom name="{name}_tip" class="tactile_tip" type="mesh" mesh="micronav_tip" '
                    f'pos="{" ".join(f(v) for v in sensing)}" xyaxes="{axes}"/>\n')
    else:
        centre_s = tuple(c + (TIP_TOP - FINGER_TIP_R) * o for c, o in zip(sensing, out))
        tip_geom = (f'{p}<geom name="{name}_tip" class="tactile_tip" type="sphere" size="{f(FINGER_TIP_R)}" '
                    f'pos="{" ".join(f(v) for v in centre_s)}"/>\n')
    return (
        f'{p}<geom name="{name}_package" type="box" size="{f(HALF)} {f(HALF)} {f(PACKAGE / 2)}" '
        f'pos="{" ".join(f(v) for v in package)}" xyaxes="{axes}" material="fsr_package" contype="0" conaffinity="0" '
        f'mass="0.0003" group="1"/>\n'
        + tip_geom
        + f'{p}<site name="{name}" pos="{" ".join(f(v) for v in sensing)}" xyaxes="{axes}" size="0.001" group="5"/>\n'
    )


def numeric_sphere_module(array, centres, out, north, indent):
    """A 2 x 2 module whose elements have sphere tips of their own and
    numeric frames (no package geom, no site)."""
    west = cross(out, north)
    text = ""
    for k, c in enumerate(centres):
        name = f"tac_{array}_{k}"
        sensing = tuple(cc + PACKAGE * o for cc, o in zip(c, out))
        centre_s = tuple(cc + (TIP_TOP - FINGER_TIP_R) * o for cc, o in zip(sensing, out))
        FINGER_FRAMES.append((name, tuple(float(f(v)) for v in sensing), axes_quat(north, west, out)))
        text += (f'{" " * indent}<geom name="{name}_tip" class="tactile_tip" type="sphere" size="{f(FINGER_TIP_R)}" '
                 f'pos="{" ".join(f(v) for v in centre_s)}"/>\n')
    return text


def sphere_module(array, centres, out, north, indent):
    """A 2 x 2 module whose elements have sphere tips of their own (the
    Karlsruhe hand's fingertips, tools/gen_hand_mjcf.py)."""
    return "".join(element(f"tac_{array}_{k}", c, out, north, indent, tip="sphere") for k, c in enumerate(centres))


def module(array, centres, out, north, geom):
    """A 2 x 2 array module ([D] Fig. 1(b)), 16 sensing points, under rubber
    that stands TIP_TOP above their sensing plane: a face of the finger's
    shell, the box `geom`. Its elements get numeric frames, and a text
    tac_<array>_pad names the geom whose face carries them; the reading shares
    that face's contacts out to the elements (elements.cpp, docs/tactile.md,
    "The module pad")."""
    west = cross(out, north)
    for k, c in enumerate(centres):
        sensing = tuple(cc + PACKAGE * o for cc, o in zip(c, out))
        FINGER_FRAMES.append((f"tac_{array}_{k}", tuple(float(f(v)) for v in sensing), axes_quat(north, west, out)))
    FINGER_PADS.append((f"tac_{array}_pad", geom))
    return ""


def tactile_finger(side):
    """The five-sided finger of deliverable Fig. 1(a) on the PG70 jaw: the
    plain finger's 20 x 30 x 60 mm with its core recessed on the inner face
    and the tip by the elements' thickness, so the grasp geometry (jaw
    opening, TCP 18 mm from the finger ends) stays that of the plain finger;
    the shell stands that thickness beyond the core's outer face and flanks. A 2 x 2 module (16 sensing points, [D] Fig. 1(b)) on each of the
    inner face, outer face, both flanks and the tip, around the grasp zone at
    the TCP's height (z = 42 mm)."""
    s = 1 if side == "pos" else -1
    tag = "fpos" if side == "pos" else "fneg"
    x_in, x_out = s * THICK, s * (THICK + 0.020)
    z_tip = 0.060 - THICK
    zc = 0.042
    up = (0.0, 0.0, -1.0)  # N toward the gripper base: the lifting direction ([D] §III-C)
    mid_x = s * (THICK + 0.010)
    o = []
    mass, ipos, diag = FINGER_INERTIA
    o.append(f'      <inertial pos="{s * ipos[0]!r} {ipos[1]!r} {ipos[2]!r}" quat="1 0 0 0" mass="{mass!r}" '
             f'diaginertia="{diag[0]!r} {diag[1]!r} {diag[2]!r}"/>\n')
    # The shell: the core with the rubber of the outer, flank and tip modules
    # over its whole faces, one box (its inner face is where the core's was,
    # behind the inner caps). One geom instead of the core and four pads
    # saves about 1,000 instructions a step each (docs/tactile.md, "The module pad").
    rubber = PACKAGE + TIP_TOP
    shell = f"pg70_finger_{side}"
    x_far = s * (THICK + 0.020 + rubber)
    o.append(f'      <geom name="{shell}" class="tactile_tip" type="box" '
             f'size="{f((0.020 + rubber) / 2)} {f(0.015 + rubber)} {f((z_tip + rubber) / 2)}" '
             f'pos="{f((x_in + x_far) / 2)} 0 {f((z_tip + rubber) / 2)}" mass="0.05"/>\n')
    grid_yz = [(y, z) for z in (zc - 0.005, zc + 0.005) for y in (-0.005, 0.005)]
    o.append(numeric_sphere_module(f"{tag}_inner", [(x_in, y, z) for y, z in grid_yz], (-s, 0.0, 0.0), up, 6))
    o.append(module(f"{tag}_outer", [(x_out, y, z) for y, z in grid_yz], (s, 0.0, 0.0), up, shell))
    grid_xz = [(mid_x + dx, z) for z in (zc - 0.005, zc + 0.005) for dx in (-0.005, 0.005)]
    o.append(module(f"{tag}_flank_yp", [(x, 0.015, z) for x, z in grid_xz], (0.0, 1.0, 0.0), up, shell))
    o.append(module(f"{tag}_flank_yn", [(x, -0.015, z) for x, z in grid_xz], (0.0, -1.0, 0.0), up, shell))
    grid_xy = [(mid_x + dx, y) for y in (-0.005, 0.005) for dx in (-0.005, 0.005)]
    o.append(module(f"{tag}_tip", [(x, y, z_tip) for x, y in grid_xy], (0.0, 0.0, 1.0), (s, 0.0, 0.0), shell))
    return "".join(o)


HEADER = "<!-- Generated by tools/gen_tactile_mjcf.py; edit the generator, not this file. -->\n"


def write(path, text):
    path.write_text(HEADER + text)
    print("wrote", path)


def main():
    pg70 = (ROOT / "grippers/pg70.xml").read_text()
    # The PG70 with the tactile fingers: the plain file's housing and drive,
    # the finger geoms replaced.
    head = pg70[: pg70.index('    <body name="pg70_finger_pos"')]
    head = head.replace("Schunk PowerCube PG70 parallel gripper.",
                        "Schunk PowerCube PG70 parallel gripper with the five-sided tactile fingers.")
    body = (
        head
        + '    <body name="pg70_finger_pos" pos="0 0 0.093">\n'
        + '      <joint name="pg70_finger_pos" class="pg70_finger" axis="1 0 0" damping="420"/>\n'
        + tactile_finger("pos")
        + "    </body>\n"
        + '    <body name="pg70_finger_neg" pos="0 0 0.093">\n'
        + '      <joint name="pg70_finger_neg" class="pg70_finger" axis="-1 0 0"/>\n'
        + tactile_finger("neg")
        + "    </body>\n  </body>\n</mujocoinclude>\n"
    )
    write(ROOT / "grippers/pg70_tactile.xml", body)
    top = (ROOT / "grippers/pg70.top.xml").read_text()
    assets = (
        "  <asset>\n"
        '    <material name="fsr_package" rgba="0.75 0.65 0.25 1" specular="0.3"/>\n'
        '    <material name="tactile_rubber" rgba="0.08 0.08 0.09 1" specular="0.1"/>\n'
        f'    <mesh name="micronav_tip" vertex="{tip_mesh()}"/>\n'
        "  </asset>\n"
    )
    frames = "  <custom>\n" + finger_frames() + "  </custom>\n"
    write(ROOT / "grippers/pg70_tactile.top.xml", top.replace("<mujocoinclude>\n", "<mujocoinclude>\n" + assets + frames, 1))

    # [D] §II calibration and §III-A/B: one element at the end of a 10 x 10 mm
    # rod along the mount's z (the tool axis, pointing down at home).
    probe = (
        "<mujocoinclude>\n"
        "  <!-- A single MicroNav element at the end of a rod ([D] §II: one element on one\n"
        "       finger for the calibration; §III-A/B: one finger for the surface\n"
        "       experiments). The element faces +z of the mount (the tool axis), N along +x. -->\n"
        '  <body name="tactile_probe" pos="0 0 0">\n'
        '    <geom name="probe_rod" type="box" size="0.005 0.005 0.030" pos="0 0 0.030" material="finger_dark" '
        'mass="0.05" contype="0" conaffinity="0" group="1"/>\n'
        + element("tac_probe_0", (0.0, 0.0, 0.060), (0.0, 0.0, 1.0), (1.0, 0.0, 0.0), 4)
        + "  </body>\n</mujocoinclude>\n"
    )
    write(ROOT / "grippers/tactile_probe.xml", probe)
    write(ROOT / "grippers/tactile_probe.top.xml", "<mujocoinclude>\n" + assets + "</mujocoinclude>\n")

    mount = (
        "<mujocoinclude>\n"
        "  <!-- A tool carried without the arm: a free body welded to a mocap target\n"
        "       that the experiment moves (a Cartesian velocity command to an ideal\n"
        "       arm; docs/tactile.md says where this differs from the RX60). Its z axis,\n"
        "       the tool axis, points down at the start, as the RX60's at home. -->\n"
        '  <body name="mount_target" mocap="true" pos="0.45 0 0.10" quat="0 1 0 0">\n'
        '    <geom name="mount_target" type="sphere" size="0.004" contype="0" conaffinity="0" group="5" rgba="0 1 0 0.3"/>\n'
        "  </body>\n"
        '  <body name="mount" pos="0.45 0 0.10" quat="0 1 0 0">\n'
        '    <freejoint name="mount_free"/>\n'
        '    <geom name="mount_flange" type="cylinder" size="0.03 0.006" material="ft_grey" mass="0.4" '
        'contype="0" conaffinity="0" group="1"/>\n'
        "    <!--@tool-->\n"
        "  </body>\n</mujocoinclude>\n"
    )
    write(ROOT / "robots/cartesian_mount.xml", mount)
    write(ROOT / "robots/cartesian_mount.top.xml",
          "<mujocoinclude>\n  <equality>\n"
          '    <weld name="mount_weld" body1="mount_target" body2="mount" solref="0.002 1" solimp="0.95 0.99 0.001"/>\n'
          "  </equality>\n</mujocoinclude>\n")
    print(f"dome radius {DOME_R * 1000:.2f} mm, dome height {DOME_H * 1000:.3f} mm, element thickness {THICK * 1000:.3f} mm")


if __name__ == "__main__":
    main()
