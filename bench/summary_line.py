#!/usr/bin/env python3
"""One line from out/run_summary.json: throughput, steps and time per simulated second,
memory, and the wall time of each phase of the steps with its share."""
import json
import sys

s = json.load(open(sys.argv[1]))
label = sys.argv[2] if len(sys.argv) > 2 else ""
sim = s["simulated_seconds"] - s["time_start"]
wall = s["wall_seconds"]
steps = s["steps_this_run"]
print(f"{label}particles {s['particles']}, steps {steps}, simulated {sim:.4g} s, wall {wall:.1f} s, "
      f"particle-steps/s {s['particle_steps_per_second']:.4g}, "
      f"pairs/s {s.get('pair_interactions_per_second', 0):.4g}, "
      f"wall s per simulated s {wall / sim:.0f}, steps per simulated s {steps / sim:.0f}, "
      f"bytes/particle {s['memory_per_particle_bytes']:.0f} (solver), "
      f"{s['peak_memory_per_particle_bytes']:.0f} (process peak)")
ph = s.get("phase_seconds", {})
share = s.get("phase_share", {})
print("  phases: " + ", ".join(f"{k} {v:.2f} s ({100 * share.get(k, 0):.1f} %)" for k, v in ph.items()))
