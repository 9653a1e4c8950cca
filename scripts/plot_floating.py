#!/usr/bin/python3
"""Plots how the floating bodies of one run moved, from its CASEDIR/out/floating.csv:
displacement of the centre along x and z, rotation and speed against time, one line per
body. Bodies are named by mkbound and, when the case folder's case.h5 is beside out/, by the
name the XML gives them (execution/special/chrono bodyfloating@id).

Usage: scripts/plot_floating.py CASEDIR/out/floating.csv [--body MKBOUND|NAME ...]
           [--moving-speed V] [--title TEXT] -o OUT
Documented in docs/plots.md.
"""

import argparse
import json
import math
import os

import matplotlib
matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from plot_common import InputError, add_title_and_output, output_paths, read_table, run_main, save_figure  # noqa: E402

PROGRAM = "plot_floating.py"
STILL_MOVING_SPEED = 1e-3  # m/s, as `surge post floating --moving-speed`


def parse_arguments():
    parser = argparse.ArgumentParser(
        prog=PROGRAM,
        description="Plot the motion of a run's floating bodies from its out/floating.csv "
        "(written by surge run): x and z displacement of the centre, rotation and speed "
        "against time.",
        epilog="Writes OUT.png and OUT.pdf (or exactly OUT if it ends in .png or .pdf). "
        "Exit code 2 on bad input. See docs/plots.md.")
    parser.add_argument("csv", metavar="FLOATING.csv", help="CASEDIR/out/floating.csv of a run")
    parser.add_argument("--body", action="append", metavar="MKBOUND|NAME",
                        help="only this body, by mkbound or by its XML name; repeat for "
                        "several (default: every body)")
    parser.add_argument("--moving-speed", type=float, default=STILL_MOVING_SPEED, metavar="V",
                        help="speed in m/s above which a body is reported as still moving at "
                        "the last output (default: 0.001, as surge post floating)")
    add_title_and_output(parser)
    return parser.parse_args()


def body_names(csv_path):
    """{mkbound: name} from CASEDIR/case.h5 beside CASEDIR/out/, or {} without it."""
    case_file = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(csv_path))), "case.h5")
    if not os.path.isfile(case_file):
        return {}, None
    try:
        import h5py
        with h5py.File(case_file, "r") as f:
            config = json.loads(f["config"].attrs["json"])
    except (ImportError, OSError, KeyError, ValueError):
        return {}, None
    return ({int(b["mkbound"]): b.get("name", "") for b in config.get("floatings", [])},
            int(config.get("dim", 3)))


def rotation_deg(q0, q, two_d):
    """Rotation from q0 to q in degrees: signed about +y in 2-D, its angle in 3-D."""
    w0, x0, y0, z0 = q0
    w, x, y, z = q
    # dq = conj(q0) * q
    dw = w0 * w + x0 * x + y0 * y + z0 * z
    dy = w0 * y - y0 * w + x0 * z - z0 * x
    if two_d:
        angle = 2 * math.degrees(math.atan2(dy, dw))
        return (angle + 180) % 360 - 180
    return 2 * math.degrees(math.acos(min(1.0, abs(dw))))


class Body:
    def __init__(self, mkbound, name):
        self.mkbound, self.name = mkbound, name
        self.t, self.c, self.v, self.q = [], [], [], []

    @property
    def label(self):
        return f"{self.name} (mkbound {self.mkbound})" if self.name else f"mkbound {self.mkbound}"


def read_bodies(path):
    table = read_table(path)
    columns = {n: table.find(n) for n in
               ("time", "mkbound", "cx", "cy", "cz", "vx", "vy", "vz", "qw", "qx", "qy", "qz")}
    values = {n: table.numbers(c) for n, c in columns.items()}
    names, dim = body_names(path)
    if dim is None:  # no case.h5: a 2-D case has no y motion at all
        dim = 2 if len(set(values["cy"])) == 1 else 3
    bodies = {}
    for i, t in enumerate(values["time"]):
        mk = int(values["mkbound"][i])
        body = bodies.setdefault(mk, Body(mk, names.get(mk, "")))
        body.t.append(t)
        body.c.append([values[k][i] for k in ("cx", "cy", "cz")])
        body.v.append([values[k][i] for k in ("vx", "vy", "vz")])
        body.q.append([values[k][i] for k in ("qw", "qx", "qy", "qz")])
    return list(bodies.values()), dim == 2


def select(bodies, wanted, path):
    if not wanted:
        return bodies
    chosen = []
    for w in wanted:
        match = [b for b in bodies if w == b.name or w == str(b.mkbound)]
        if not match:
            present = ", ".join(b.label for b in bodies)
            raise InputError(f"--body {w}: no such body in {path}; present: {present}")
        chosen += [b for b in match if b not in chosen]
    return chosen


def main():
    args = parse_arguments()
    output_paths(args.output)  # a bad -o fails before any work
    if not args.moving_speed >= 0:
        raise InputError(f"--moving-speed {args.moving_speed:g}: expected a speed >= 0 in m/s")
    bodies, two_d = read_bodies(args.csv)
    if not bodies:
        raise InputError(f"{args.csv}: no body rows (expected one row per body and output)")
    bodies = select(bodies, args.body, args.csv)

    figure, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    for body in bodies:
        t = np.asarray(body.t)
        c = np.asarray(body.c)
        speed = np.linalg.norm(np.asarray(body.v), axis=1)
        rotation = np.array([rotation_deg(body.q[0], q, two_d) for q in body.q])
        dx, dz = 1e3 * (c[:, 0] - c[0, 0]), 1e3 * (c[:, 2] - c[0, 2])
        axes[0].plot(t, dx, label=body.label)
        axes[1].plot(t, dz, label=body.label)
        axes[2].plot(t, rotation, label=body.label)
        axes[3].plot(t, speed, label=body.label)
        moving = speed[-1] > args.moving_speed
        print(f"{body.label}: dx = {dx[-1]:.4g} mm, dz = {dz[-1]:.4g} mm at t = {t[-1]:.6g} s; "
              f"max speed {speed.max():.4g} m/s, max |rotation| {np.abs(rotation).max():.4g} deg; "
              f"final speed {speed[-1]:.3g} m/s: "
              + (f"STILL MOVING (> {args.moving_speed:g} m/s)" if moving else "at rest"))
    axes[3].axhline(args.moving_speed, color="k", linestyle=":", linewidth=1,
                    label=f"still-moving threshold {args.moving_speed:g} m/s")
    axes[0].set_ylabel("x − x₀ [mm]")
    axes[1].set_ylabel("z − z₀ [mm]")
    axes[2].set_ylabel("rotation about y [deg]" if two_d else "rotation [deg]")
    axes[3].set_ylabel("speed [m/s]")
    axes[3].set_xlabel("t [s]")
    for a in axes:
        a.grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize="small")
    axes[3].legend(loc="best", fontsize="small")
    if args.title:
        axes[0].set_title(args.title)
    figure.tight_layout()
    save_figure(figure, args.output)


if __name__ == "__main__":
    run_main(main, PROGRAM)
