#!/usr/bin/env python3
"""The whole robot's rigid-body mass, centre of mass and inertia about it, from a URDF.

Sums every link's inertia (moved to the robot's centre of mass by the parallel-axis theorem,
I_c = sum_k R_k I_k R_kᵀ + m_k (|d_k|² 1 − d_k d_kᵀ)) with the joints at given angles, and a
ballast as a point mass in the root link's frame. Revolute joints of castor's URDFs only (their
axes may be any unit vector); fixed joints are rigid.

Usage: tools/whole_robot_inertia.py URDF [--joint NAME=DEG]... [--ballast KG X Y Z]
"""
import argparse
import sys
import xml.etree.ElementTree as ET

import numpy as np


def vector(text):
    return np.array([float(x) for x in text.split()])


def rotation(axis, angle_rad):
    """Rodrigues: the rotation by angle_rad about the unit vector axis."""
    a = axis / np.linalg.norm(axis)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(angle_rad) * k + (1 - np.cos(angle_rad)) * k @ k


def rpy_matrix(rpy):
    r, p, y = rpy
    return rotation(np.array([0, 0, 1.0]), y) @ rotation(np.array([0, 1.0, 0]), p) @ rotation(np.array([1.0, 0, 0]), r)


def origin(element):
    o = element.find("origin") if element is not None else None
    if o is None:
        return np.eye(3), np.zeros(3)
    return rpy_matrix(vector(o.get("rpy", "0 0 0"))), vector(o.get("xyz", "0 0 0"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("urdf")
    ap.add_argument("--joint", action="append", default=[], metavar="NAME=DEG")
    ap.add_argument("--ballast", nargs=4, type=float, metavar=("KG", "X", "Y", "Z"))
    args = ap.parse_args()
    try:
        root = ET.parse(args.urdf).getroot()
    except (OSError, ET.ParseError) as e:
        print(f"whole_robot_inertia.py: {args.urdf}: {e}", file=sys.stderr)
        return 2
    angles = {}
    joint_names = {j.get("name") for j in root.findall("joint")}
    for item in args.joint:
        name, _, deg = item.partition("=")
        if name not in joint_names:
            print(f"whole_robot_inertia.py: --joint {item}: no joint '{name}' in {args.urdf}", file=sys.stderr)
            return 2
        try:
            angles[name] = np.radians(float(deg))
        except ValueError:
            print(f"whole_robot_inertia.py: --joint {item}: expected NAME=DEGREES", file=sys.stderr)
            return 2
    links = {l.get("name"): l for l in root.findall("link")}
    children = {j.find("child").get("link") for j in root.findall("joint")}
    roots = [n for n in links if n not in children]
    if len(roots) != 1:
        print(f"whole_robot_inertia.py: {args.urdf}: expected one root link, found {roots}", file=sys.stderr)
        return 2
    pose = {roots[0]: (np.eye(3), np.zeros(3))}  # link frame in the root frame
    pending = list(root.findall("joint"))
    while pending:
        placed = [j for j in pending if j.find("parent").get("link") in pose]
        if not placed:
            print(f"whole_robot_inertia.py: {args.urdf}: joints not connected to the root", file=sys.stderr)
            return 2
        for j in placed:
            R_p, p_p = pose[j.find("parent").get("link")]
            R_o, p_o = origin(j)
            R = R_p @ R_o
            if j.get("type") in ("revolute", "continuous"):
                axis = vector(j.find("axis").get("xyz")) if j.find("axis") is not None else np.array([1.0, 0, 0])
                R = R @ rotation(axis, angles.get(j.get("name"), 0.0))
            pose[j.find("child").get("link")] = (R, p_p + R_p @ p_o)
            pending.remove(j)
    masses = []  # (kg, position in the root frame, inertia about its own centre in the root frame)
    for name, link in links.items():
        inertial = link.find("inertial")
        if inertial is None:
            continue
        R_l, p_l = pose[name]
        R_i, p_i = origin(inertial)
        I = inertial.find("inertia")
        g = lambda k: float(I.get(k, "0"))
        I_i = np.array([[g("ixx"), g("ixy"), g("ixz")], [g("ixy"), g("iyy"), g("iyz")], [g("ixz"), g("iyz"), g("izz")]])
        R = R_l @ R_i
        masses.append((float(inertial.find("mass").get("value")), p_l + R_l @ p_i, R @ I_i @ R.T))
    if args.ballast:
        masses.append((args.ballast[0], np.array(args.ballast[1:]), np.zeros((3, 3))))
    m_kg = sum(m for m, _, _ in masses)
    c_m = sum(m * p for m, p, _ in masses) / m_kg
    J = np.zeros((3, 3))
    for m, p, I in masses:
        d = p - c_m
        J += I + m * (d @ d * np.eye(3) - np.outer(d, d))
    print(f"mass {m_kg:.4f} kg, centre of mass ({c_m[0]*1e3:.2f}, {c_m[1]*1e3:.2f}, {c_m[2]*1e3:.2f}) mm in the root frame")
    print("inertia about the centre of mass, root axes, kg m^2:")
    for row in J:
        print("  " + "  ".join(f"{x:+.5f}" for x in row))
    return 0


if __name__ == "__main__":
    sys.exit(main())
