#!/usr/bin/python3
"""Plots boulder displacement against the initial position X_B0/X_b for several boulders and
scales, one line per (boulder, scale), as the founding study's Figs. 3-10.

Usage: scripts/plot_displacement.py RESULTS.csv [RESULTS2.csv ...] [--scaled|--no-scaled]
           [--boulders B111,B112] [--exp FILE.csv] [--title TEXT] -o OUT
Input: the results.csv of `surge campaign`. Documented in docs/plots.md.
"""

import argparse
import itertools

import matplotlib
matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

from plot_common import InputError, add_title_and_output, output_paths, read_table, run_main, save_figure  # noqa: E402

PROGRAM = "plot_displacement.py"
BOULDER, SCALE, POSITION = "boulder", "scale", "xb0_over_xb"
DISPLACEMENT, DISPLACEMENT_OVER_S = "displacement [m]", "displacement_over_S [m]"
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*"]
LINESTYLES = ["-", "--", ":", "-."]


def parse_arguments():
    parser = argparse.ArgumentParser(
        prog=PROGRAM,
        description="Plot boulder displacement against X_B0/X_b, one series per "
        "(boulder, scale), from `surge campaign` results.csv files (columns boulder, scale, "
        "xb0_over_xb, xb0 [m], displacement [m], displacement_over_S [m], mode, "
        "wall_time [s]).",
        epilog="Writes OUT.png and OUT.pdf (or exactly OUT if it ends in .png or .pdf). "
        "Exit code 2 on bad input. See docs/plots.md.")
    parser.add_argument("results", nargs="+", metavar="RESULTS.csv",
                        help="one or more results CSV files (rows are pooled)")
    parser.add_argument("--scaled", action=argparse.BooleanOptionalAction, default=None,
                        help="plot 'displacement_over_S [m]' so that scales compare "
                        "(default: on when the rows hold several scales, off for one)")
    parser.add_argument("--boulders", metavar="B111,B112",
                        help="plot only these boulders (comma-separated; default: all)")
    parser.add_argument("--exp", metavar="FILE.csv",
                        help="experimental points, columns boulder, xb0_over_xb, "
                        "displacement [m] (plotted as given, also with --scaled)")
    add_title_and_output(parser)
    return parser.parse_args()


def read_rows(paths, value_columns):
    """(boulder, scale, position, {column: value}) for every row of every file."""
    rows = []
    for path in paths:
        table = read_table(path)
        boulders, scales = table.strings(BOULDER), table.strings(SCALE)
        positions = table.numbers(POSITION)
        values = {column: table.numbers(column) for column in value_columns}
        for i, (boulder, scale, position) in enumerate(zip(boulders, scales, positions)):
            if not boulder:
                raise InputError(f"{path}:{table.rows[i][0]}: column '{BOULDER}' is empty "
                                 "(expected a boulder name, e.g. B111)")
            rows.append((boulder, scale, position, {c: v[i] for c, v in values.items()}))
    return rows


def selected(rows, boulders_option, source):
    if not boulders_option:
        return rows
    wanted = [b.strip() for b in boulders_option.split(",") if b.strip()]
    present = sorted({row[0] for row in rows})
    missing = [b for b in wanted if b not in present]
    if missing:
        raise InputError(f"{source}: no rows for boulder(s) {', '.join(missing)}; "
                         f"available: {', '.join(present)}")
    return [row for row in rows if row[0] in wanted]


def scale_order(scale):
    """Numeric scales in numeric order, then any others by name."""
    try:
        return (0, float(scale), scale)
    except ValueError:
        return (1, 0.0, scale)


def main():
    args = parse_arguments()
    output_paths(args.output)  # a bad -o fails before any work
    rows = read_rows(args.results, [DISPLACEMENT, DISPLACEMENT_OVER_S])
    rows = selected(rows, args.boulders, ", ".join(args.results))
    scales = sorted({row[1] for row in rows}, key=scale_order)
    scaled = len(scales) > 1 if args.scaled is None else args.scaled
    y_column = DISPLACEMENT_OVER_S if scaled else DISPLACEMENT
    boulders = sorted({row[0] for row in rows})
    palette = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    colours = dict(zip(boulders, itertools.cycle(palette)))

    figure, axes = plt.subplots(figsize=(8, 5))
    for boulder in boulders:
        for k, scale in enumerate(scales):
            points = sorted((row[2], row[3][y_column]) for row in rows
                            if row[0] == boulder and row[1] == scale)
            if not points:
                continue
            # colour tells the boulder, marker and line style the scale
            axes.plot([p[0] for p in points], [p[1] for p in points], color=colours[boulder],
                      marker=MARKERS[k % len(MARKERS)], linestyle=LINESTYLES[k % len(LINESTYLES)],
                      label=f"{boulder}, scale {scale}")
            print(f"{boulder}, scale {scale}: {len(points)} points, {y_column} "
                  f"{min(p[1] for p in points):.4g} to {max(p[1] for p in points):.4g}")
    if args.exp:
        experiment(args, axes, colours)
    axes.set_xlabel("X_B0 / X_b [-]")
    axes.set_ylabel("displacement / S [m]" if scaled else "displacement [m]")
    axes.grid(True, alpha=0.3)
    axes.legend(fontsize="small")
    if args.title:
        axes.set_title(args.title)
    save_figure(figure, args.output)


def experiment(args, axes, colours):
    table = read_table(args.exp)
    rows = [(b, "", x, {DISPLACEMENT: d}) for b, x, d in
            zip(table.strings(BOULDER), table.numbers(POSITION), table.numbers(DISPLACEMENT))]
    rows = selected(rows, args.boulders, args.exp)
    for boulder in sorted({row[0] for row in rows}):
        points = sorted((row[2], row[3][DISPLACEMENT]) for row in rows if row[0] == boulder)
        axes.plot([p[0] for p in points], [p[1] for p in points], linestyle="none",
                  marker="o", markersize=9, markerfacecolor="none", markeredgewidth=1.5,
                  color=colours.get(boulder, "black"), label=f"{boulder}, experiment")


if __name__ == "__main__":
    run_main(main, PROGRAM)
