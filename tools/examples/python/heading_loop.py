#!/usr/bin/python3
"""Closes a heading loop in Python: a 20 Hz PI controller on yaw steers the robot by sweeping
one hind hip forward and the other back (differential hip target offsets).

The heading it controls is the yaw averaged over the last stroke cycle: the alternate stroke
swings the body's yaw at the stroke frequency, and a controller that chased that swing would
saturate on it and bias its mean output.

Run it on scenes/paper_body.toml (the alternate gait on castor's earlier, more damped hull): there
+0.15 rad on the left hip and -0.15 rad on the right turn it right at about 2.5 deg/s, so the
plant is roughly yaw' = -0.29 rad/s per rad of differential offset, and the offset's limit caps
the turn rate. On scenes/alternate.toml, whose hull carries castor's CFD damping, the stroke drives
the roll mode at resonance and swings the yaw by +-26 deg, and a differential hip offset no longer
steers it (measured: +0.15 rad turns it 5 deg right over 4 s, then it drifts back; 0.05 rad turns
it left); `castor run --set control.type=heading_hold` steers by the legs' amplitude difference
instead, which does. The gains below give the linear loop
s^2 + 0.29 KP s + 0.29 KI (damping ratio about 1.5, time constant about 1.5 s); the integral
stops while the output is at its limit (anti-windup), so the long saturated turn does not
overshoot.

    PYTHONPATH=build/default/python /usr/bin/python3 tools/examples/python/heading_loop.py \
        scenes/paper_body.toml --heading 30 --out out/py_heading.png
"""
import argparse
import collections
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import castor  # noqa: E402

p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
p.add_argument("scene")
p.add_argument("--heading", type=float, default=30.0, help="commanded heading after 2 s, deg")
p.add_argument("--duration", type=float, default=20.0)
p.add_argument("--out", default="out/py_heading.png")
a = p.parse_args()

scene = castor.load_scene(a.scene, set={"simulation.duration": a.duration,
                                        "analysis.settle_time": min(10.0, a.duration / 2)})
names = scene.joint_names
left, right = names.index("left_hip"), names.index("right_hip")
KP, KI, LIMIT, RATE_HZ = 3.0, 0.3, 0.15, 20.0
integral = 0.0
cycle = collections.deque(maxlen=round(RATE_HZ / scene["gait.frequency"]))  # one stroke of yaw samples


def heading_controller(t, sensors):
    global integral
    target = math.radians(a.heading) if t >= 2.0 else 0.0
    cycle.append(sensors["posture_rad"][2])
    error = target - sum(cycle) / len(cycle)
    unclipped = -(KP * error + KI * (integral + error / RATE_HZ))
    if abs(unclipped) < LIMIT:  # anti-windup: integrate only while the output is not saturated
        integral += error / RATE_HZ
    d = float(np.clip(-(KP * error + KI * integral), -LIMIT, LIMIT))
    offsets = np.zeros(len(names))
    offsets[left], offsets[right] = d, -d
    return offsets


# The theory prescribes the joints from the gait alone, so a controller runs the reference only.
sim = castor.Simulation(scene, theory=False, controller=heading_controller, controller_rate_hz=RATE_HZ)
rec = sim.run()
yaw = np.degrees(rec["yaw"])
final = yaw[rec["t"] > a.duration - 2.0].mean()
print(f"heading over the last 2 s: {final:.1f} deg (commanded {a.heading:.1f} deg)")

fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
ax1.plot(rec["t"], yaw, label="yaw")
ax1.axhline(a.heading, color="k", lw=0.8, ls=":", label="command")
ax1.set_ylabel("yaw (deg)")
ax1.legend()
ax2.plot(rec["x"], rec["y"])
ax2.set_xlabel("t (s) / x (m)")
ax2.set_ylabel("y (m)")
fig.tight_layout()
fig.savefig(a.out, dpi=110)
print(f"wrote {a.out}")
