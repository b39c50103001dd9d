#!/usr/bin/env python3
"""Writes humanoid.urdf: forcedist's bundled test humanoid.

A 31-DoF, ~62 kg biped written for this project: 6-DoF legs (hip yaw, roll,
pitch; knee; ankle pitch, roll), a 3-DoF waist, a 2-DoF neck and 7-DoF arms
long enough to reach a table in front of it. Every link has an inertial from
its primitive shape and mass; collisions are primitives (box feet, a sphere under each palm),
so any DART collision detector takes it. The pelvis is the root: the loader
gives it a floating joint.

    python3 examples/models/humanoid/make_humanoid.py > examples/models/humanoid/humanoid.urdf

With --variant it writes the test suite's other humanoid instead
(tests/data/robots/variant_humanoid.urdf): every name prefixed with "h2_",
each foot touching through four small spheres under the sole's corners, a
gripper on each hand whose second finger is a mimic joint, and two sensor
frames (IMU, camera) without <inertial> on fixed joints.
"""

import argparse
import math

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--variant", action="store_true", help="write the test suite's variant humanoid")
VARIANT = parser.parse_args().variant
PREFIX = "h2_" if VARIANT else ""


def box_inertia(m, x, y, z):
    return (m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12)


def cylinder_inertia(m, r, length):
    side = m * (3 * r * r + length * length) / 12
    return (side, side, m * r * r / 2)


def sphere_inertia(m, r):
    i = 2 * m * r * r / 5
    return (i, i, i)


def fmt(*values):
    return " ".join(f"{v:.6g}" for v in values)


out = []


def link(name, mass, com, inertia, visual=None, collision=None, extra_collisions=()):
    ixx, iyy, izz = inertia
    out.append(f'  <link name="{PREFIX}{name}">')
    out.append("    <inertial>")
    out.append(f'      <origin xyz="{fmt(*com)}" rpy="0 0 0"/>')
    out.append(f'      <mass value="{mass:.6g}"/>')
    out.append(f'      <inertia ixx="{ixx:.6g}" ixy="0" ixz="0" iyy="{iyy:.6g}" iyz="0" izz="{izz:.6g}"/>')
    out.append("    </inertial>")
    for tag, shape in (("visual", visual), ("collision", collision)):
        if shape is None:
            continue
        origin, geometry = shape
        out.append(f"    <{tag}>")
        out.append(f'      <origin xyz="{fmt(*origin)}" rpy="0 0 0"/>')
        out.append(f"      <geometry>{geometry}</geometry>")
        if tag == "visual":
            out.append('      <material name="grey"/>')
        out.append(f"    </{tag}>")
    for origin, geometry in extra_collisions:
        out.append("    <collision>")
        out.append(f'      <origin xyz="{fmt(*origin)}" rpy="0 0 0"/>')
        out.append(f"      <geometry>{geometry}</geometry>")
        out.append("    </collision>")
    out.append("  </link>")


def bare_link(name):
    """A frame without <inertial> (a sensor): the loader gives it a token mass."""
    out.append(f'  <link name="{PREFIX}{name}"/>')


def fixed_joint(name, parent, child, origin):
    out.append(f'  <joint name="{PREFIX}{name}" type="fixed">')
    out.append(f'    <parent link="{PREFIX}{parent}"/>')
    out.append(f'    <child link="{PREFIX}{child}"/>')
    out.append(f'    <origin xyz="{fmt(*origin)}" rpy="0 0 0"/>')
    out.append("  </joint>")


def joint(name, parent, child, origin, axis, lower, upper, effort, velocity, mimic=None):
    out.append(f'  <joint name="{PREFIX}{name}" type="revolute">')
    out.append(f'    <parent link="{PREFIX}{parent}"/>')
    out.append(f'    <child link="{PREFIX}{child}"/>')
    out.append(f'    <origin xyz="{fmt(*origin)}" rpy="0 0 0"/>')
    out.append(f'    <axis xyz="{fmt(*axis)}"/>')
    out.append(f'    <limit lower="{lower:.6g}" upper="{upper:.6g}" effort="{effort:.6g}" velocity="{velocity:.6g}"/>')
    if mimic:
        out.append(f'    <mimic joint="{PREFIX}{mimic}" multiplier="1" offset="0"/>')
    out.append("  </joint>")


def box(x, y, z):
    return f'<box size="{fmt(x, y, z)}"/>'


def cylinder(r, length):
    return f'<cylinder radius="{r:.6g}" length="{length:.6g}"/>'


def sphere(r):
    return f'<sphere radius="{r:.6g}"/>'


def small_link(name, mass=0.5, r=0.04):
    """A short actuator housing between two joints of one limb."""
    link(name, mass, (0, 0, 0), sphere_inertia(mass, r), ((0, 0, 0), sphere(r)))


deg = math.pi / 180
X, Y, Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)

# Lengths (m) and masses (kg).
HIP_Y, HIP_DROP = 0.09, 0.06
THIGH, SHIN, ANKLE_HEIGHT = 0.40, 0.40, 0.08
FOOT = (0.22, 0.12, 0.04)
FOOT_FORWARD = 0.035
SHOULDER_Y, SHOULDER_Z = 0.19, 0.38
UPPER_ARM, FOREARM = 0.28, 0.26
PALM = (0.09, 0.07, 0.03)
PALM_SPHERE = 0.035
SOLE_SPHERE = 0.01
FINGER = 0.06

out.append('<?xml version="1.0"?>')
out.append(f'<robot name="{PREFIX}forcedist_humanoid">')
out.append('  <material name="grey"><color rgba="0.6 0.6 0.65 1"/></material>')

pelvis = (0.18, 0.26, 0.14)
link("pelvis", 8.0, (0, 0, 0.02), box_inertia(8.0, *pelvis), ((0, 0, 0.02), box(*pelvis)),
     ((0, 0, 0.02), box(*pelvis)))

for side, sign in (("left", 1), ("right", -1)):
    s = f"{side}_"
    joint(s + "hip_yaw", "pelvis", s + "hip_yaw_link", (0, sign * HIP_Y, -HIP_DROP), Z,
          -45 * deg, 45 * deg, 120, 8)
    small_link(s + "hip_yaw_link", 1.0, 0.05)
    joint(s + "hip_roll", s + "hip_yaw_link", s + "hip_roll_link", (0, 0, 0), X,
          (-25 if sign > 0 else -45) * deg, (45 if sign > 0 else 25) * deg, 200, 8)
    small_link(s + "hip_roll_link", 1.0, 0.05)
    joint(s + "hip_pitch", s + "hip_roll_link", s + "thigh", (0, 0, 0), Y, -120 * deg, 45 * deg, 200, 8)
    link(s + "thigh", 6.0, (0, 0, -THIGH / 2), cylinder_inertia(6.0, 0.06, THIGH),
         ((0, 0, -THIGH / 2), cylinder(0.06, THIGH)), ((0, 0, -THIGH / 2), cylinder(0.06, THIGH)))
    joint(s + "knee", s + "thigh", s + "shin", (0, 0, -THIGH), Y, 0, 150 * deg, 250, 10)
    link(s + "shin", 3.0, (0, 0, -SHIN / 2), cylinder_inertia(3.0, 0.045, SHIN),
         ((0, 0, -SHIN / 2), cylinder(0.045, SHIN)), ((0, 0, -SHIN / 2), cylinder(0.045, SHIN)))
    joint(s + "ankle_pitch", s + "shin", s + "ankle_link", (0, 0, -SHIN), Y, -60 * deg, 45 * deg, 150, 10)
    small_link(s + "ankle_link", 0.5, 0.035)
    joint(s + "ankle_roll", s + "ankle_link", s + "foot", (0, 0, 0), X, -30 * deg, 30 * deg, 100, 10)
    foot_centre = (FOOT_FORWARD, 0, -ANKLE_HEIGHT + FOOT[2] / 2)
    if VARIANT:  # four spheres whose lowest points are the sole's corners
        spheres = [((FOOT_FORWARD + sx * FOOT[0] / 2, sy * FOOT[1] / 2, -ANKLE_HEIGHT + SOLE_SPHERE), sphere(SOLE_SPHERE))
                   for sx in (-1, 1) for sy in (-1, 1)]
        link(s + "foot", 1.2, foot_centre, box_inertia(1.2, *FOOT), (foot_centre, box(*FOOT)), None, spheres)
    else:
        link(s + "foot", 1.2, foot_centre, box_inertia(1.2, *FOOT), (foot_centre, box(*FOOT)),
             (foot_centre, box(*FOOT)))

joint("waist_yaw", "pelvis", "waist_yaw_link", (0, 0, 0.1), Z, -60 * deg, 60 * deg, 150, 6)
small_link("waist_yaw_link", 1.0, 0.05)
joint("waist_roll", "waist_yaw_link", "waist_roll_link", (0, 0, 0), X, -30 * deg, 30 * deg, 150, 6)
small_link("waist_roll_link", 1.0, 0.05)
torso = (0.2, 0.3, 0.42)
joint("waist_pitch", "waist_roll_link", "torso", (0, 0, 0), Y, -30 * deg, 60 * deg, 200, 6)
link("torso", 13.0, (0, 0, 0.22), box_inertia(13.0, *torso), ((0, 0, 0.22), box(*torso)),
     ((0, 0, 0.22), box(*torso)))

joint("neck_yaw", "torso", "neck_link", (0, 0, 0.47), Z, -80 * deg, 80 * deg, 20, 6)
small_link("neck_link", 0.4, 0.03)
joint("neck_pitch", "neck_link", "head", (0, 0, 0.03), Y, -40 * deg, 40 * deg, 20, 6)
link("head", 3.0, (0, 0, 0.1), sphere_inertia(3.0, 0.1), ((0, 0, 0.1), sphere(0.1)),
     ((0, 0, 0.1), sphere(0.1)))

for side, sign in (("left", 1), ("right", -1)):
    s = f"{side}_"
    joint(s + "shoulder_pitch", "torso", s + "shoulder_link", (0, sign * SHOULDER_Y, SHOULDER_Z), Y,
          -180 * deg, 60 * deg, 80, 8)
    small_link(s + "shoulder_link", 0.6, 0.04)
    joint(s + "shoulder_roll", s + "shoulder_link", s + "shoulder_roll_link", (0, sign * 0.05, 0), X,
          (-10 if sign > 0 else -160) * deg, (160 if sign > 0 else 10) * deg, 80, 8)
    small_link(s + "shoulder_roll_link", 0.5, 0.04)
    joint(s + "shoulder_yaw", s + "shoulder_roll_link", s + "upper_arm", (0, 0, 0), Z,
          -90 * deg, 90 * deg, 60, 8)
    link(s + "upper_arm", 2.0, (0, 0, -UPPER_ARM / 2), cylinder_inertia(2.0, 0.04, UPPER_ARM),
         ((0, 0, -UPPER_ARM / 2), cylinder(0.04, UPPER_ARM)),
         ((0, 0, -UPPER_ARM / 2), cylinder(0.04, UPPER_ARM)))
    joint(s + "elbow", s + "upper_arm", s + "forearm", (0, 0, -UPPER_ARM), Y, -145 * deg, 0, 60, 10)
    link(s + "forearm", 1.2, (0, 0, -FOREARM / 2), cylinder_inertia(1.2, 0.035, FOREARM),
         ((0, 0, -FOREARM / 2), cylinder(0.035, FOREARM)),
         ((0, 0, -FOREARM / 2), cylinder(0.035, FOREARM)))
    joint(s + "wrist_yaw", s + "forearm", s + "wrist_yaw_link", (0, 0, -FOREARM), Z,
          -90 * deg, 90 * deg, 20, 10)
    small_link(s + "wrist_yaw_link", 0.3, 0.03)
    joint(s + "wrist_pitch", s + "wrist_yaw_link", s + "wrist_pitch_link", (0, 0, 0), Y,
          -70 * deg, 70 * deg, 20, 10)
    small_link(s + "wrist_pitch_link", 0.3, 0.03)
    joint(s + "wrist_roll", s + "wrist_pitch_link", s + "hand", (0, 0, 0), X, -70 * deg, 70 * deg, 20, 10)
    # The palm touches through one sphere whose lowest point is the palm's
    # centre (link z = -0.1): a single contact point, as a point contact
    # in a stack models it.
    palm_centre = (0, 0, -0.05)
    link(s + "hand", 0.5, palm_centre, box_inertia(0.5, *PALM), (palm_centre, box(PALM[0], PALM[1], 0.1)),
         ((0, 0, -0.1 + PALM_SPHERE), sphere(PALM_SPHERE)))
    if VARIANT:  # a two-finger gripper: the second finger mimics the first
        for finger, mimic in (("finger_a", None), ("finger_b", s + "finger_a")):
            joint(s + finger, s + "hand", s + finger + "_link", (0.03 if mimic is None else -0.03, 0, -0.08), Y,
                  -0.5, 0.5, 5, 2, mimic)
            link(s + finger + "_link", 0.05, (0, 0, -FINGER / 2), cylinder_inertia(0.05, 0.008, FINGER),
                 ((0, 0, -FINGER / 2), cylinder(0.008, FINGER)))

if VARIANT:
    bare_link("imu")
    fixed_joint("imu_mount", "torso", "imu", (0, 0, 0.2))
    bare_link("camera")
    fixed_joint("camera_mount", "head", "camera", (0.08, 0, 0.1))

out.append("</robot>")
print("\n".join(out))
