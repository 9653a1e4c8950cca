#!/usr/bin/env python3
"""How many of the pair loop's lanes are useful, on a lattice, for a given cell size.

A model of the search of solver/include/surge/solver/sph/neighbour_grid.hpp and the blocks
of schemes/pair_loop.hpp: particle a at a random place in its cell; every row of cells (all
cells along x at one cross-section) whose cross-section meets the support ball is clipped
to the cells that meet the ball's chord, as add_rows clips it; the lattice points (spacing
dp = 1, at half-integer coordinates) in those cells are the row's candidates, computed in
blocks of LANES. Prints, per cell size, the share of candidates and of computed lanes that
lie within the support (bench/README.md, "where the lanes go").

    bench/lane_model.py [--samples N] [--exact-rows]

--exact-rows trims each row to the chord itself instead of to whole cells (what sorting the
particles by x within their cells would allow).

Lengths are in dp. 2-D: the dam break of bench/ (coefh 1.2, h = 1.2 sqrt(2) dp);
3-D: SPHERIC 2 (h = 2 dp). The support radius is 2h; Surge's cells are h (support / 2).
"""
import argparse
import itertools
import math

import numpy as np

LANES = 8


def lattice(lo, hi):
    """Lattice coordinates (half-integers) in [lo, hi)."""
    return np.arange(math.ceil(lo - 0.5), math.ceil(hi - 0.5)) + 0.5


def shares(dim, support, cell, samples, rng, exact_rows=False):
    """(useful share of candidates, useful share of lanes, candidates, pairs) per particle."""
    reach = int(math.ceil(support / cell)) + 1
    candidates = lanes = inside = 0
    for _ in range(samples):
        p = rng.random(dim) * cell
        for offsets in itertools.product(range(-reach, reach + 1), repeat=dim - 1):
            lo = [o * cell for o in offsets]
            hi = [(o + 1) * cell for o in offsets]
            gap2 = sum(max(lo[i] - p[i + 1], 0.0, p[i + 1] - hi[i]) ** 2 for i in range(dim - 1))
            if gap2 >= support * support:
                continue
            half = math.sqrt(support * support - gap2)
            if exact_rows:
                x0, x1 = p[0] - half, p[0] + half
            else:
                x0 = math.floor((p[0] - half) / cell) * cell
                x1 = (math.floor((p[0] + half) / cell) + 1) * cell
            axes = [lattice(x0, x1)] + [lattice(lo[i], hi[i]) for i in range(dim - 1)]
            grid = np.meshgrid(*axes, indexing="ij")
            r2 = sum((g - p[i]) ** 2 for i, g in enumerate(grid))
            n = r2.size
            candidates += n
            lanes += -(-n // LANES) * LANES
            inside += int((r2 < support * support).sum())
    return inside / candidates, inside / lanes, candidates / samples, inside / samples


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=1500, help="particles per 2-D case (3-D: a fifth)")
    parser.add_argument("--exact-rows", action="store_true", help="trim rows to the chord, not to cells")
    args = parser.parse_args()
    rng = np.random.default_rng(1)
    cases = [(2, 1.2 * math.sqrt(2)), (3, 2.0)]   # (dimension, h in dp)
    print("dim  cell/h  useful/candidates  useful/lanes  candidates  pairs")
    for dim, h in cases:
        samples = args.samples if dim == 2 else max(1, args.samples // 5)
        for cell in (h, 2 * h / 3, h / 2):
            c_share, l_share, cands, pairs = shares(dim, 2 * h, cell, samples, rng, args.exact_rows)
            print(f"{dim:>3}  {cell / h:6.3f}  {c_share:17.3f}  {l_share:12.3f}  {cands:10.1f}  {pairs:5.1f}")


if __name__ == "__main__":
    main()
