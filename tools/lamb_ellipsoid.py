#!/usr/bin/python3
"""The added mass and inertia of an ellipsoid in unbounded potential flow (Lamb 1932, Hydrodynamics,
6th ed., sec. 114 and 373; the same formulas as Newman 1977, Marine Hydrodynamics, sec. 4.15), about
its centre and about another point, written as the reference table castor cfd compares the hull's
oscillations with (data/cfd/reference/lamb_ellipsoid.csv). Nothing of castor is called.

  semi-axes a, b, c along x, y, z; V = 4/3 pi a b c;
  alpha0 = a b c int_0^inf dl / ((a^2 + l) D(l)),  D = sqrt((a^2 + l)(b^2 + l)(c^2 + l)),  beta0, gamma0 likewise;
  m11 = alpha0 / (2 - alpha0) rho V  (m22 with beta0, m33 with gamma0);
  I11 = rho V / 5 (b^2 - c^2)^2 (gamma0 - beta0) / (2 (b^2 - c^2) + (b^2 + c^2)(beta0 - gamma0)),  I22, I33 by cycling.
About a point O with the centre at r = C - O, the velocity of C is v_O + w x r, so the kinetic energy gives
the rotational diagonal I_O = I_C + diag(m22 r_z^2 + m33 r_y^2, m11 r_z^2 + m33 r_x^2, m11 r_y^2 + m22 r_x^2).

  /usr/bin/python3 tools/lamb_ellipsoid.py A B C RHO RX RY RZ > data/cfd/reference/lamb_ellipsoid.csv
"""
import math
import sys

import numpy as np


def depolarisation(a, b, c):
    """alpha0, beta0, gamma0 by the trapezoidal rule in x = ln(l), l from 1e-14 to 1e14 times a^2."""
    x = np.linspace(math.log(1e-14 * a * a), math.log(1e14 * a * a), 400001)
    lam = np.exp(x)
    d = np.sqrt((a * a + lam) * (b * b + lam) * (c * c + lam))
    out = []
    for s in (a, b, c):
        f = lam / ((s * s + lam) * d)  # dl = l dx
        out.append(a * b * c * float(np.sum((f[1:] + f[:-1]) * 0.5 * np.diff(x))))
    return out


def main():
    if len(sys.argv) != 8:
        sys.exit(__doc__)
    a, b, c, rho, rx, ry, rz = map(float, sys.argv[1:])
    al, be, ga = depolarisation(a, b, c)
    V = 4.0 / 3.0 * math.pi * a * b * c
    m = [al / (2 - al) * rho * V, be / (2 - be) * rho * V, ga / (2 - ga) * rho * V]
    def rot(p2, q2, pq0, qq0):  # about the axis normal to the p and q axes
        return rho * V / 5.0 * (p2 - q2) ** 2 * (qq0 - pq0) / (2 * (p2 - q2) + (p2 + q2) * (pq0 - qq0))
    I = [rot(b * b, c * c, be, ga), rot(c * c, a * a, ga, al), rot(a * a, b * b, al, be)]
    IO = [I[0] + m[1] * rz * rz + m[2] * ry * ry, I[1] + m[0] * rz * rz + m[2] * rx * rx, I[2] + m[0] * ry * ry + m[1] * rx * rx]
    print("# Added mass (kg) and inertia (kg m^2) of an ellipsoid in unbounded potential flow: Lamb 1932, Hydrodynamics, sec. 373")
    print(f"# (Newman 1977, Marine Hydrodynamics, sec. 4.15), semi-axes a = {a} m, b = {b} m, c = {c} m, rho = {rho} kg/m^3;")
    print(f"# alpha0 = {al:.6f}, beta0 = {be:.6f}, gamma0 = {ga:.6f}. Rotations about the moment point, the centre at r = ({rx}, {ry}, {rz}) m")
    print("# from it (I_O = I_C plus the translational added masses times the offsets squared). Written by tools/lamb_ellipsoid.py.")
    print("dof,added,added_about_centre")
    for name, v, vc in zip(["surge", "sway", "heave", "roll", "pitch", "yaw"], m + IO, m + I):
        print(f"{name},{v:.6g},{vc:.6g}")


if __name__ == "__main__":
    main()
