#!/usr/bin/env python3
"""Writes the MJCF fragments of the Karlsruhe (ARMAR-III) five-finger right
hand (docs/boxes.md, "The Karlsruhe five-finger hand"):

    mjcf/hands/karlsruhe_hand.xml       the hand, mounted at <!--@tool--> of a robot fragment
    mjcf/hands/karlsruhe_hand.top.xml   couplings, actuators, sensors, tactile assets

Kinematics after Simox's ArmarIII-RightHand.xml (softbankrobotics-research/Simox,
VirtualRobot/data/robots/ArmarIII): palm part 1 36 mm above the hand base;
palm part 2 at (-8.7, -13.5, 29.25) mm from part 1 (Simox gives it a revolute
joint about -y that its end effector lists as static: fixed here); finger
bases at (0, y, 40.4) mm from palm part 2 with y = 0 (index, 40.2 in Simox),
27, 51, 73 mm; the thumb base at (-48.9, 0, 29.25) mm from palm part 1; 40.2 mm
between a finger's two joints; finger joints about -y (they curl toward -x,
the palm side), thumb joints about +y (it curls toward +z). The link shapes
are ours (Simox's are Inventor meshes): capsules and boxes of a human hand's
size. Fingertip pads: a 2 x 2 module of MicroNav elements, each with a
sphere-cap tip, a drawn package and a site of its own
(gen_tactile_mjcf.sphere_module), named tac_<finger>_tip_<k> so
tactile::TactileSensors finds them.

    tools/gen_hand_mjcf.py
"""
import math
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import gen_tactile_mjcf as tac  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent / "mjcf"
f = tac.f
MM = 0.001

PALM1_Z = 36 * MM
PALM2_POS = (-8.7 * MM, -13.5 * MM, 29.25 * MM)
FINGER_BASES = [("index", 0.0), ("middle", 27 * MM), ("ring", 51 * MM), ("pinky", 73 * MM)]
FINGER_BASE_Z = {"index": 40.2 * MM}  # Simox: 40.2 for the index, 40.4 for the others
THUMB_BASE = (-48.9 * MM, 0.0, 29.25 * MM)
PROXIMAL = 40.2 * MM  # between a finger's two joints
DISTAL = 32 * MM      # ours: the distal link's length
FINGER_R = 9 * MM     # ours: half the finger's width
THUMB_R = 10 * MM
JOINT_MAX = math.pi / 2  # ours (Simox: 0-180 deg); 90 deg per joint closes a fist
LINK_MASS = 0.02
# The hand's geoms collide with objects (contype 1, conaffinity 1: the
# object's contype meets the hand's conaffinity) but not with each other
# (contype 2 never meets conaffinity 1): no self-collision. Ours: a fist
# would otherwise need the links' exact shapes.
HAND = 'contype="2" conaffinity="1" condim="3" friction="0.5 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001"'


def pads(name, centres, out, north, indent):
    text = tac.sphere_module(name, centres, out, north, indent)
    return text.replace('class="tactile_tip"', 'class="tactile_tip" contype="2" conaffinity="1"')


def finger(name, y, indent):
    p = " " * indent
    z0 = FINGER_BASE_Z.get(name, 40.4 * MM)
    zc = DISTAL * 0.6
    centres = [(-FINGER_R, yy, zz) for zz in (zc - 0.005, zc + 0.005) for yy in (-0.005, 0.005)]
    return (
        f'{p}<body name="karlsruhe_{name}_proximal" pos="0 {f(y)} {f(z0)}">\n'
        f'{p}  <joint name="karlsruhe_{name}_j0" type="hinge" axis="0 -1 0" range="0 {f(JOINT_MAX)}" damping="0.05" armature="0.0005"/>\n'
        f'{p}  <geom name="karlsruhe_{name}_proximal" type="capsule" size="{f(FINGER_R)}" fromto="0 0 0 0 0 {f(PROXIMAL)}" '
        f'material="finger_dark" mass="{f(LINK_MASS)}" {HAND} group="1"/>\n'
        f'{p}  <body name="karlsruhe_{name}_distal" pos="0 0 {f(PROXIMAL)}">\n'
        f'{p}    <joint name="karlsruhe_{name}_j1" type="hinge" axis="0 -1 0" range="0 {f(JOINT_MAX)}" damping="0.05" armature="0.0005"/>\n'
        f'{p}    <geom name="karlsruhe_{name}_distal" type="box" size="{f(FINGER_R)} {f(FINGER_R)} {f(DISTAL / 2)}" '
        f'pos="0 0 {f(DISTAL / 2)}" material="finger_dark" mass="{f(LINK_MASS)}" {HAND} group="1"/>\n'
        + pads(f"{name}_tip", centres, (-1.0, 0.0, 0.0), (0.0, 0.0, -1.0), indent + 4)
        + f'{p}  </body>\n{p}</body>\n'
    )


def thumb(indent):
    p = " " * indent
    xc = -DISTAL * 0.6
    centres = [(xx, yy, FINGER_R) for xx in (xc + 0.005, xc - 0.005) for yy in (-0.005, 0.005)]
    return (
        f'{p}<body name="karlsruhe_thumb_proximal" pos="{" ".join(f(v) for v in THUMB_BASE)}">\n'
        f'{p}  <joint name="karlsruhe_thumb_j0" type="hinge" axis="0 1 0" range="0 {f(JOINT_MAX)}" damping="0.05" armature="0.0005"/>\n'
        f'{p}  <geom name="karlsruhe_thumb_proximal" type="capsule" size="{f(THUMB_R)}" fromto="0 0 0 {f(-PROXIMAL)} 0 0" '
        f'material="finger_dark" mass="{f(LINK_MASS)}" {HAND} group="1"/>\n'
        f'{p}  <body name="karlsruhe_thumb_distal" pos="{f(-PROXIMAL)} 0 0">\n'
        f'{p}    <joint name="karlsruhe_thumb_j1" type="hinge" axis="0 1 0" range="0 {f(JOINT_MAX)}" damping="0.05" armature="0.0005"/>\n'
        f'{p}    <geom name="karlsruhe_thumb_distal" type="box" size="{f(DISTAL / 2)} {f(FINGER_R)} {f(FINGER_R)}" '
        f'pos="{f(-DISTAL / 2)} 0 0" material="finger_dark" mass="{f(LINK_MASS)}" {HAND} group="1"/>\n'
        + pads("thumb_tip", centres, (0.0, 0.0, 1.0), (1.0, 0.0, 0.0), indent + 4)
        + f'{p}  </body>\n{p}</body>\n'
    )


def box_geom(name, lo, hi, mass, indent, material="pg70_grey"):
    c = [(a + b) / 2 for a, b in zip(lo, hi)]
    h = [(b - a) / 2 for a, b in zip(lo, hi)]
    return (f'{" " * indent}<geom name="{name}" type="box" size="{" ".join(f(v) for v in h)}" '
            f'pos="{" ".join(f(v) for v in c)}" material="{material}" mass="{f(mass)}" {HAND} group="1"/>\n')


def hand():
    palm_x = (-FINGER_R - 8.7 * MM, 21 * MM - 8.7 * MM)  # the palm side flush with the fingers' palm side
    o = ["<mujocoinclude>\n",
         "  <!-- The Karlsruhe (ARMAR-III) five-finger right hand after Simox's ArmarIII-RightHand.xml\n"
         "       (tools/gen_hand_mjcf.py says what is Simox's and what is ours). Hand base frame: z along\n"
         "       the fingers, the palm facing -x, the fingers spread along +y. The grasp centre point\n"
         "       (Simox's GCP R) is the site karlsruhe_gcp: its z is the approach direction. -->\n",
         '  <body name="karlsruhe_hand" pos="0 0 0">\n',
         '    <site name="karlsruhe_gcp" pos="-0.040 0.020 0.090" euler="0 -0.785398 0" size="0.004" rgba="1 0 0 1" group="5"/>\n',
         '    <site name="tcp" pos="0 0 0.130" size="0.004" rgba="1 0 0 1" group="5"/>\n',
         f'    <geom name="karlsruhe_wrist" type="cylinder" size="0.030 0.018" pos="0 {f(23 * MM)} 0.018" material="ft_grey" mass="0.10" {HAND} group="1"/>\n',
         f'    <body name="karlsruhe_palm1" pos="0 0 {f(PALM1_Z)}">\n',
         box_geom("karlsruhe_palm1", (palm_x[0], -23.5 * MM, 0.0), (palm_x[1], 69.5 * MM, 29.25 * MM), 0.15, 6),
         box_geom("karlsruhe_thenar", (-45 * MM, -12 * MM, 14 * MM), (palm_x[0], 12 * MM, 33 * MM), 0.03, 6),
         '      <body name="karlsruhe_palm2" pos="' + " ".join(f(v) for v in PALM2_POS) + '">\n',
         box_geom("karlsruhe_palm2", (-FINGER_R, -10 * MM, 0.0), (21 * MM, 83 * MM, 40.4 * MM), 0.15, 8)]
    for name, y in FINGER_BASES:
        o.append(finger(name, y, 8))
    o.append("      </body>\n")
    o.append(thumb(6))
    o.append("    </body>\n  </body>\n</mujocoinclude>\n")
    return "".join(o)


def top():
    names = ["thumb"] + [n for n, _ in FINGER_BASES]
    eq = "".join(
        f'    <joint name="karlsruhe_{n}_coupling" joint1="karlsruhe_{n}_j1" joint2="karlsruhe_{n}_j0" polycoef="0 1 0 0 0" solref="0.004 1"/>\n'
        for n in names)
    act = "".join(
        f'    <position name="karlsruhe_{n}" joint="karlsruhe_{n}_j0" kp="0.5" ctrlrange="0 {f(JOINT_MAX)}" forcerange="-1 1"/>\n'
        for n in names)
    sens = "".join(f'    <jointpos name="karlsruhe_{n}_j{j}" joint="karlsruhe_{n}_j{j}"/>\n' for n in names for j in (0, 1))
    return (
        "<mujocoinclude>\n"
        "  <asset>\n"
        '    <material name="fsr_package" rgba="0.75 0.65 0.25 1" specular="0.3"/>\n'
        '    <material name="tactile_rubber" rgba="0.08 0.08 0.09 1" specular="0.1"/>\n'
        "  </asset>\n"
        "  <!-- The real hand is fluidic with fewer actuators than joints. Ours: one actuator per\n"
        "       finger on its proximal joint (5 actuators, 10 joints), the distal joint coupled 1:1\n"
        "       to the proximal one by a joint equality (docs/boxes.md says why and what is chosen). -->\n"
        f"  <equality>\n{eq}  </equality>\n"
        f"  <actuator>\n{act}  </actuator>\n"
        f"  <sensor>\n{sens}  </sensor>\n"
        "</mujocoinclude>\n"
    )


HEADER = "<!-- Generated by tools/gen_hand_mjcf.py; edit the generator, not this file. -->\n"


def write(path, text):
    path.write_text(HEADER + text)
    print("wrote", path)


def main():
    write(ROOT / "hands/karlsruhe_hand.xml", hand())
    write(ROOT / "hands/karlsruhe_hand.top.xml", top())


if __name__ == "__main__":
    main()
