#!/usr/bin/python3
"""Figures of a castor cfd study, from its report (DIR/cfd.json) and its cases' force histories
(RUNS/<id>/forces.csv). castor cfd runs it on the report it is about to publish; run by hand:

  /usr/bin/python3 tools/plot_cfd.py out/cfd/validation out/cfd/validation/runs

Writes into DIR whichever of these the study has data for:
  cfd_convergence.png  steady cases: |F| over the iterations, relative to its last value, and the residuals
  cfd_drag.png         sphere and plate: C_D against the published value and its tolerance band
  cfd_hull.png         the hull in a stream: drag and F_z against speed (CFD, castor's fit of it, the scene's fit)
  cfd_incidence.png    the hull at incidence and sideslip: normal force and moment against the angle, castor's Munk moment
  cfd_oscillation.png  the oscillations: the force along the moved axis over the cycles, and its added mass and damping
  cfd_web.png          webs along the gait: thrust, lateral and vertical force and the hip moment over the last cycle,
                       the CFD's beside castor's law (DIR/web_<case>.csv, written by the report)
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    head, body = rows[0], rows[1:]
    return {h: [float(r[i]) for r in body] for i, h in enumerate(head)}


def cases_of(report, kind):
    for g in report["groups"]:
        if g["kind"] == kind:
            yield g


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    out, runs = sys.argv[1], sys.argv[2]
    with open(os.path.join(out, "cfd.json")) as f:
        report = json.load(f)
    cases = report["cases"]

    # Iterative convergence of the steady cases.
    steady = [(i, c) for i, c in cases.items()
              if c.get("status") == "completed" and "oscillation" not in c.get("case", {}) and "web" not in c.get("case", {})]
    if steady:
        fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
        for i, c in steady:
            p = os.path.join(runs, i, "forces.csv")
            if not os.path.exists(p):
                continue
            h = read_csv(p)
            mag = [math.sqrt(x * x + y * y + z * z) for x, y, z in zip(h["fx_N"], h["fy_N"], h["fz_N"])]
            ax.plot(h["iteration"], [m / mag[-1] for m in mag], lw=0.8, label=i if len(steady) <= 12 else None)
            r = os.path.join(runs, i, "residuals.csv")
            if os.path.exists(r):
                res = read_csv(r)
                if "p" in res:
                    ax2.semilogy(res["time"], res["p"], lw=0.7)
        ax.set_ylim(0.9, 1.1)
        ax.set_xlabel("iteration")
        ax.set_ylabel("|F| / |F| at the last iteration")
        ax.set_title("Force over the iterations")
        ax.grid(alpha=0.3)
        if len(steady) <= 12:
            ax.legend(fontsize=6)
        ax2.set_xlabel("iteration")
        ax2.set_ylabel("initial residual of p")
        ax2.set_title("Pressure residual")
        ax2.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "cfd_convergence.png"), dpi=110)
        plt.close(fig)

    # Canonical bodies against published drag.
    checks = [c for c in report["checks"] if c["quantity"].startswith("drag coefficient")]
    if checks:
        fig, ax = plt.subplots(figsize=(7, 4))
        x = range(len(checks))
        ax.errorbar(x, [c["reference"] for c in checks], yerr=[c["reference"] * c["tolerance"] for c in checks], fmt="s", color="k",
                    capsize=6, label="published, with the tolerance")
        ax.plot(x, [c["cfd"] for c in checks], "o", color="C3", label="castor cfd (OpenFOAM)")
        ax.set_xticks(list(x))
        ax.set_xticklabels([c["case"] for c in checks], rotation=15, fontsize=8)
        ax.set_ylabel("drag coefficient C_D")
        ax.grid(alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(out, "cfd_drag.png"), dpi=110)
        plt.close(fig)

    # The hull in a stream.
    fits = [g["fit"] for g in cases_of(report, "hull") if "fit" in g]
    if fits:
        fit = fits[0]
        pts = fit["points"]
        u = [p["speed_mps"] for p in pts]
        us = [max(u) * k / 100 for k in range(101)]
        poly = lambda c, s: c[0] + c[1] * s + c[2] * s * s  # noqa: E731
        fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
        ax.plot(u, [p["drag_N"] for p in pts], "o", color="C3", label="CFD (OpenFOAM, k-omega SST)")
        ax.plot(us, [poly(fit["cfd_fit_x"], s) for s in us], "-", color="C3", label="castor's fit of the CFD")
        ax.plot(us, [poly(fit["scene_fit_x"], s) for s in us], "--", color="k", label="the scene's fit (the paper's, (3-29))")
        ax.set_xlabel("forward speed u, m/s")
        ax.set_ylabel("drag -F_x, N")
        ax.grid(alpha=0.3)
        ax.legend()
        ax.set_title("Drag of the hull")
        ax2.plot(u, [p["fz_N"] for p in pts], "o", color="C0", label="CFD F_z")
        ax2.plot(us, [poly(fit["scene_fit_z"], s) for s in us], "--", color="k", label="the scene's F_z (the paper's, (3-30))")
        ax2.set_xlabel("forward speed u, m/s")
        ax2.set_ylabel("F_z, N (body +z)")
        ax2.grid(alpha=0.3)
        ax2.legend()
        ax2.set_title("Vertical force at zero incidence")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "cfd_hull.png"), dpi=110)
        plt.close(fig)

    # Incidence and sideslip.
    hull_pts = []
    for i, c in cases.items():
        k = c.get("case", {})
        if c.get("status") == "completed" and k.get("body") == "hull" and "oscillation" not in k:
            hull_pts.append((k["speed_mps"], k["incidence_deg"], k["sideslip_deg"], c["result"]["force_N"], c["result"]["moment_Nm"]))
    derivs = [d for g in cases_of(report, "hull") for d in g.get("derivatives", [])]
    angled = [p for p in hull_pts if p[1] != 0 or p[2] != 0]
    if angled and derivs:
        centre = report["hull_centre_B_m"]

        def about_centre(F, M):  # M_C = M_O - r x F
            r = centre
            return [M[0] - (r[1] * F[2] - r[2] * F[1]), M[1] - (r[2] * F[0] - r[0] * F[2]), M[2] - (r[0] * F[1] - r[1] * F[0])]

        fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
        for d in derivs:
            u0 = d["speed_mps"]
            for ax, key_angle, fi, mi, mkey, label in ((axes[0], 1, 2, 1, "munk_dM_dalpha_Nm_per_rad", "incidence"),
                                                        (axes[1], 2, 1, 2, "munk_dN_dbeta_Nm_per_rad", "sideslip")):
                sel = sorted([p for p in hull_pts if abs(p[0] - u0) < 1e-9 and p[3 - key_angle] == 0], key=lambda p: p[key_angle])
                sel = [p for p in sel if (p[1] if key_angle == 1 else p[2]) != 0 or (p[1] == 0 and p[2] == 0)]
                if len(sel) < 2 or mkey not in d:
                    continue
                ang = [p[key_angle] for p in sel]
                ax.plot(ang, [about_centre(p[3], p[4])[mi] for p in sel], "o-", label=f"CFD moment, u = {u0:g} m/s")
                ax.plot(ang, [p[3][fi] for p in sel], "s:", label=f"CFD force, u = {u0:g} m/s")
                amax = max(abs(a) for a in ang)
                ax.plot([-amax, amax], [-d[mkey] * math.radians(amax), d[mkey] * math.radians(amax)], "--", color="k", lw=0.8,
                        label=f"castor's Munk moment, u = {u0:g} m/s")
                ax.set_xlabel(f"{label}, degrees")
        axes[0].set_ylabel("F_z (N) and M_y about the hull's centre (N m)")
        axes[1].set_ylabel("F_y (N) and M_z about the hull's centre (N m)")
        for ax in axes:
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "cfd_incidence.png"), dpi=110)
        plt.close(fig)

    # Oscillations.
    osc = [(i, c) for i, c in cases.items() if c.get("status") == "completed" and "oscillation" in c.get("case", {})]
    if osc:
        fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
        for i, c in osc[:12]:
            p = os.path.join(runs, i, "forces.csv")
            if not os.path.exists(p):
                continue
            h = read_csv(p)
            dof = ["surge", "sway", "heave", "roll", "pitch", "yaw"].index(c["case"]["oscillation"]["dof"])
            col = ["fx_N", "fy_N", "fz_N", "mx_Nm", "my_Nm", "mz_Nm"][dof]
            y = h[col]
            peak = max(abs(v) for v in y) or 1.0
            ax.plot(h["time_s"], [v / peak for v in y], lw=0.7, label=i)
        ax.set_xlabel("t, s")
        ax.set_ylabel("force or moment along the moved axis / its peak")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
        runs_ = [r for g in cases_of(report, "hull_oscillation") for r in g.get("runs", [])]
        for dof in sorted({r["dof"] for r in runs_}):
            sel = sorted([r for r in runs_ if r["dof"] == dof and r["speed_mps"] == 0], key=lambda r: r["amplitude"])
            if sel:
                ax2.plot([r["amplitude"] * 2 * math.pi * r["frequency_hz"] for r in sel], [r["damping"] for r in sel], "o-", label=f"{dof}, still water")
        ax2.set_xlabel("amplitude x angular frequency (m/s or rad/s)")
        ax2.set_ylabel("equivalent linear damping")
        ax2.grid(alpha=0.3)
        if ax2.get_legend_handles_labels()[0]:
            ax2.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "cfd_oscillation.png"), dpi=110)
        plt.close(fig)

    # Webs along the gait: the CFD beside castor's law, and the law fitted to the fit cases
    # (web_fitted_<case>.csv) where the report has one; a row per case, against the cycle's phase.
    runs = [r for g in cases_of(report, "web") for r in g.get("runs", [])]
    runs = [r for r in runs if os.path.exists(os.path.join(out, f"web_{r['case']}.csv"))]
    if runs:
        roles = {c["case"]: c["role"] for c in report.get("web_fit", {}).get("cases", [])}
        fig, axes = plt.subplots(len(runs), 4, figsize=(16, 2.8 * len(runs)), squeeze=False)
        for row, r in zip(axes, runs):
            w = r["case"]
            h = read_csv(os.path.join(out, f"web_{w}.csv"))
            fitted_path = os.path.join(out, f"web_fitted_{w}.csv")
            f = read_csv(fitted_path) if os.path.exists(fitted_path) else None
            t = h["time_s"]
            period = (t[-1] - t[0]) * len(t) / max(len(t) - 1, 1)
            phase = [(x - t[0]) / period for x in t]
            for ax, q, name in zip(row, ["fx_N", "fy_N", "fz_N", "my_hip_Nm"],
                                   ["thrust F_x, N", "lateral F_y, N", "vertical F_z, N", "hip moment M_y, N m"]):
                ax.plot(phase, h["cfd_" + q], "k", lw=1.2, label="CFD")
                ax.plot(phase, h["law_" + q], "--", color="C0", lw=1.0, label="scene's law")
                if f is not None:
                    ax.plot(phase, f["fitted_" + q], "-", color="C3", lw=1.0, label="fitted law")
                ax.set_title(f"{w} ({roles.get(w, 'fit').replace('_', ' ')}): {name}", fontsize=7)
                ax.grid(alpha=0.3)
            row[0].set_ylabel("last cycle", fontsize=8)
        for ax in axes[-1]:
            ax.set_xlabel("phase of the last cycle")
        axes[0][0].legend(fontsize=6)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "cfd_web.png"), dpi=110)
        plt.close(fig)

if __name__ == "__main__":
    main()
