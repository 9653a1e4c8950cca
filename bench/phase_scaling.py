#!/usr/bin/env python3
"""From two out/run_summary.json of the same case and steps, one run with 1 thread and one
with N threads: each phase's speed-up, the share of the N-thread step it takes, and the
part of it that did not scale, as Amdahl's law reads it.

    bench/phase_scaling.py ONE_THREAD.json N_THREADS.json

A phase that takes t1 with 1 thread and tN with N behaves as if a fraction
f = (N tN / t1 - 1) / (N - 1) of it ran serially (Amdahl 1967: tN = t1 (f + (1 - f)/N)).
Everything that keeps a phase from scaling (a serial loop, a barrier, memory bandwidth
shared by the cores, a noisy machine) counts into f, so f is an upper bound of its serial
part. The last line sums f t1 over the phases: the step's non-scaling time, as a share of
the N-thread step; and the step time this predicts for 64 threads."""
import json
import sys

one, many = (json.load(open(p)) for p in sys.argv[1:3])
n = many["threads"]
if one["threads"] != 1 or n < 2 or one["steps_this_run"] != many["steps_this_run"]:
    sys.exit("phase_scaling.py: needs a 1-thread and an N-thread summary of the same steps")
t1, tn = one["phase_seconds"], many["phase_seconds"]
step_n = sum(tn.values())
serial = 0.0
rows = []
for k in t1:
    if t1[k] <= 0 or tn.get(k, 0) <= 0:
        continue
    f = min(1.0, max(0.0, (n * tn[k] / t1[k] - 1) / (n - 1)))
    serial += f * t1[k]
    rows.append(f"{k} {t1[k] / tn[k]:.2f}x, {100 * tn[k] / step_n:.1f} % of the step, "
                f"not scaling {100 * f * t1[k] / step_n:.2f} % of the step")
print(f"  1 -> {n} threads: step {sum(t1.values()) / step_n:.2f}x; " + "; ".join(rows))
step_64 = serial + (sum(t1.values()) - serial) / 64
print(f"  not scaling in all: {100 * serial / step_n:.2f} % of the {n}-thread step; "
      f"predicted 64-thread speed-up over 1 thread: {sum(t1.values()) / step_64:.1f}x")
