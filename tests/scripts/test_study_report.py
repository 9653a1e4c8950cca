#!/usr/bin/python3
"""scripts/study_report.py on hand-made campaign tables whose every check has a known outcome
(docs/campaign.md, "The results page"). Run by ctest as scripts.study_report.checks."""

import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "study_report.py")
HEADER = ("boulder,scale,xb0_over_xb,xb0 [m],displacement [m],displacement_over_S [m],mode,"
          "wall_time [s],final_speed [m/s],still_moving,run\n")

STUDY = """<study name="t">
  <basecase file="base.xml"/>
  <slope toex="1.65" toez="0" gradient="0.1"/>
  <boulder name="B111" length="0.01" width="0.01" height="0.01" density="2015" kfric="0.6"/>
  <boulder name="B112" length="0.01" width="0.01" height="0.02" density="2015" kfric="0.6"/>
  <boulder name="B211" length="0.02" width="0.01" height="0.01" density="2015" kfric="0.6"/>
  <boulder name="B121" length="0.01" width="0.02" height="0.01" density="2015" kfric="0.6"/>
  <positions ratios="1.0 1.05"/>
  <scales values="1 20"/>
</study>
"""
BASE = '<case><casedef><geometry><definition dp="0.0025"/></geometry></casedef></case>\n'


def row(boulder, scale, ratio, d, mode="sliding", moving="no", speed=0.0, run=None, wall=600):
    run = run or f"scale_{scale}/{boulder}_r{ratio}"
    return (f"{boulder},{scale},{ratio},{2.1 * ratio * scale},{d * scale},{d},{mode},{wall},"
            f"{speed},{moving},{run}\n")


# Scale 1 and 20 (displacement / S in m). B211 < B111 everywhere but at 1.05, scale 20;
# B111 falls past X_b at both scales, B112 only at scale 1; Froude: B111 +10 % and -20 %,
# B112 +10 % and +40 % (outside), B211 at 1.0 not counted (none at scale 20), at 1.05 +350 %;
# B112 at 1.0, scale 20 still moving; B121 copies B111.
ROWS = [
    row("B111", 1, 1.0, 0.100), row("B111", 20, 1.0, 0.110),
    row("B111", 1, 1.05, 0.050), row("B111", 20, 1.05, 0.040),
    row("B112", 1, 1.0, 0.060), row("B112", 20, 1.0, 0.066, moving="yes", speed=0.004),
    row("B112", 1, 1.05, 0.050), row("B112", 20, 1.05, 0.070),
    row("B211", 1, 1.0, 0.020), row("B211", 20, 1.0, 0.001, mode="none"),
    row("B211", 1, 1.05, 0.010), row("B211", 20, 1.05, 0.045),
    row("B121", 1, 1.0, 0.100, run="scale_1/B111_r1"),
    row("B121", 20, 1.0, 0.110, run="scale_20/B111_r1"),
]


def write(path, text):
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


class StudyReport(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = self.tmp.name
        self.dir = os.path.join(self.root, "campaign")
        os.makedirs(self.dir)
        write(os.path.join(self.root, "study.xml"), STUDY)
        write(os.path.join(self.root, "base.xml"), BASE)
        write(os.path.join(self.dir, "results.csv"), HEADER + "".join(ROWS))
        write(os.path.join(self.dir, "breaking.csv"),
              "scale,xb [m],xb_over_S [m],tb [s],tb_over_sqrtS [s],wall_time [s]\n"
              "1,2.1215,2.1215,2.27,2.27,528\n20,42.3013,2.115065,10.1073,2.26,530\n")
        os.makedirs(os.path.join(self.root, "docs"))
        self.page_path = os.path.join(self.root, "docs", "study.md")

    def tearDown(self):
        self.tmp.cleanup()

    def run_script(self, *extra):
        return subprocess.run([sys.executable, SCRIPT, self.dir, "--study", os.path.join(self.root, "study.xml"),
                               "-o", self.page_path, *extra], capture_output=True, text=True)

    def report(self, *extra):
        r = self.run_script(*extra)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(self.page_path, encoding="utf-8") as f:
            return f.read()

    def test_every_check_with_its_figures(self):
        page = self.report()
        self.assertIn("- 14 of 16 boulder cases done: the tables below hold those done", page)
        self.assertIn("base case [`base.xml`](../base.xml), dp 2.5 mm", page)
        self.assertIn("B121 differs from B111 only in its width", page)
        self.assertIn("| 20 | 42.3013 | 2.1151 | 10.107 | 2.260 |", page)
        self.assertIn("| B112 | 1 | 60.0, sliding | 66.0, sliding, moving |", page)
        # Stopped: 11 of the 12 runs (the twin's 2 rows left out).
        self.assertIn("(one still moving is flagged): **does not hold**", page)
        self.assertIn("- 11 of 12 boulders had stopped", page)
        self.assertIn("- B112 at X_B0/X_b = 1, scale 20: still moving at the end (4.00 mm/s)", page)
        # B211 below B111 at 3 of 4 positions.
        self.assertIn("moves less than B111: **does not hold**", page)
        self.assertIn("- B211 moved less than B111 at 3 of 4 positions", page)
        self.assertIn("- scale 20, X_B0/X_b = 1.05: B111 40.0 mm, B211 45.0 mm  ← not less", page)
        # The fall past X_b: B112 at scale 20 rises.
        self.assertIn("- B112, scale 20: 66.0 mm at X_B0/X_b = 1, 70.0 mm at X_B0/X_b = 1.05 (|displacement| / S)  ← does not decrease", page)
        self.assertIn("B111 and B112 move less: **does not hold**", page)
        # Froude: 5 pairs slide at both scales (B211 at 1.0 does not), 3 within 25 %.
        self.assertIn("- 3 of 5 pairs that slide at both scales within 25 %", page)
        self.assertIn("- B111 at X_B0/X_b = 1, scale 20: 110.0 mm against 100.0 mm at scale 1, +10.0 %", page)
        self.assertIn("- B112 at X_B0/X_b = 1.05, scale 20: 70.0 mm against 50.0 mm at scale 1, +40.0 %  ← outside 25 %", page)
        self.assertIn("- B211 at X_B0/X_b = 1, scale 20: 1.0 mm against 20.0 mm at scale 1, -95.0 %  (not counted: sliding / none)", page)
        # X_b / S: -0.30 %.
        self.assertIn("X_b / S within 2 % of scale 1: **holds**", page)
        # Without a position past X_b the fall past it is not measurable.
        write(os.path.join(self.root, "study.xml"), STUDY.replace('ratios="1.0 1.05"', 'ratios="1.0 1.025"'))
        self.assertIn("### Past X_b (X_b and past it) B111 and B112 move less: not measurable yet", self.report())
        self.assertIn("- scale 20: X_b / S = 2.1151 m against 2.1215 m, -0.3 %", page)
        self.assertNotIn("Convergence", page)
        self.assertIn("### No boulder moved before the wave reached it: not measurable yet", page)
        self.assertTrue(os.path.getsize(os.path.join(self.root, "docs", "study", "displacement.png")) > 10000)

    def test_a_boulder_moved_by_still_water_is_flagged(self):
        # B111 at 1.0, scale 1 creeps 5 mm at t = 0.5 s, long before t_b - 0.5 = 1.77 s; B112
        # moves only at 2.0 s (the wave). The other runs have no floating.csv: not counted.
        for run, moves_at in (("scale_1/B111_r1.0", 0.5), ("scale_1/B112_r1.0", 2.0)):
            out = os.path.join(self.dir, run, "case", "out")
            os.makedirs(out)
            lines = ["time [s],cx [m],cz [m]"]
            for k in range(31):
                t = 0.1 * k
                lines.append(f"{t:.1f},{2.1 + (0.005 if t >= moves_at else 0.0)},0.045")
            write(os.path.join(out, "floating.csv"), "\n".join(lines) + "\n")
        page = self.report()
        self.assertIn("### No boulder moved before the wave reached it: **does not hold**", page)
        self.assertIn("- 1 of 2 boulders moved less than 0.5 dp before the wave reached them", page)
        self.assertIn("- B111 at X_B0/X_b = 1, scale 1: moved 5.0 mm / S by t / √S = 0.50 s, in still water", page)
        self.assertIn("| B111 | 1 | 100.0, sliding, moved before the wave | 110.0, sliding |", page)

    def test_the_page_is_the_same_but_for_its_timings(self):
        first = self.report()
        write(os.path.join(self.dir, "results.csv"),
              HEADER + "".join(r.replace(",600,", ",700,") for r in ROWS))
        second = self.report()
        cost = first.index("## Cost")
        self.assertEqual(first[:cost], second[:cost])
        self.assertNotEqual(first[cost:], second[cost:])

    def fine_campaign(self, rows, breaking=(1, 2.13), subset=None):
        """A convergence campaign's folder: results.csv with rows, breaking.csv with
        (scale, X_b) or none; subset: the study file's <convergence> attributes."""
        if subset:
            write(os.path.join(self.root, "study.xml"), STUDY.replace(
                "</study>", f'<convergence basecase="base.xml" {subset}/>\n</study>'))
        fine = os.path.join(self.root, "fine")
        os.makedirs(fine, exist_ok=True)
        write(os.path.join(fine, "results.csv"), HEADER + "".join(rows))
        write(os.path.join(fine, "breaking.csv"), "scale,xb [m],xb_over_S [m],tb [s],tb_over_sqrtS [s],wall_time [s]\n"
              + (f"{breaking[0]},{breaking[1]},{breaking[1]},2.28,2.28,4000\n" if breaking else ""))
        return fine

    def test_convergence_case_by_case(self):
        fine = self.fine_campaign([row("B111", 1, 1.0, 0.090), row("B211", 1, 1.0, 0.030)])
        page = self.report("--convergence", fine)
        self.assertIn("### Convergence: the finer dp within 20 %: **does not hold**", page)
        self.assertIn("- B111 at X_B0/X_b = 1, scale 1: 100.0 mm here, 90.0 mm at the finer dp: +11.1 %", page)
        self.assertIn("- B211 at X_B0/X_b = 1, scale 1: 20.0 mm here, 30.0 mm at the finer dp: -33.3 %  ← outside 20 %", page)
        self.assertIn("scale 1 X_b = 2.1300 m", page)

    def test_convergence_not_finished(self):
        """The subset of the study file (B111 at 1.0 and 1.05): one case done of two, then none."""
        subset = 'boulders="B111" positions="1.0 1.05" scales="1"'
        fine = self.fine_campaign([row("B111", 1, 1.0, 0.090)], subset=subset)
        page = self.report("--convergence", fine)
        self.assertIn("### Convergence: the finer dp within 20 %: **holds so far** (not every case done)", page)
        self.assertIn("- 1 of 2 cases of the subset done", page)
        self.assertIn("| convergence/scale_1/breaking | 4000 |", page)
        self.assertIn("| convergence/scale_1/B111_r1.0 | 600 |", page)
        # The tables as the campaign writes them before its first case is done: headers only.
        fine = self.fine_campaign([], breaking=None)
        page = self.report("--convergence", fine)
        self.assertIn("### Convergence: the finer dp within 20 %: not measurable yet", page)
        self.assertIn("- 0 of 2 cases of the subset done", page)

    def test_convergence_with_a_width_twin_is_finished_when_both_are_there(self):
        """B121's row copies B111's run: it counts as a case done, not as a run compared."""
        fine = self.fine_campaign([row("B111", 1, 1.0, 0.090), row("B121", 1, 1.0, 0.090, run="scale_1/B111_r1")],
                                  subset='boulders="B111 B121" positions="1.0" scales="1"')
        page = self.report("--convergence", fine)
        self.assertIn("### Convergence: the finer dp within 20 %: **holds**\n", page)
        self.assertIn("- 2 of 2 cases of the subset done", page)

    def test_offsets_pair_by_position_not_by_ratio(self):
        # With offsets X_B0/X_b differs between the scales (X_b + 0.05 S against X_b S), so the
        # pairs are found by the run's position; boulders that did not move are not counted.
        write(os.path.join(self.root, "study.xml"), STUDY.replace('ratios="1.0 1.05"', 'offsets="0 0.05"'))
        rows = [row("B111", 1, 1.0, 0.100, run="scale_1/B111_o0"),
                row("B111", 20, 1.0, 0.105, run="scale_20/B111_o0"),
                row("B111", 1, 1.0236, 0.050, run="scale_1/B111_o0.05"),
                row("B111", 20, 1.0236, 0.040, run="scale_20/B111_o0.05"),
                row("B211", 1, 1.0, 0.0, mode="none", run="scale_1/B211_o0"),
                row("B211", 1, 1.0236, 0.0, mode="none", run="scale_1/B211_o0.05")]
        rows[3] = rows[3].replace(",1.0236,", ",1.0239,", 1)
        write(os.path.join(self.dir, "results.csv"), HEADER + "".join(rows))
        page = self.report()
        self.assertIn("X_B0 − X_b = 0, 0.05 m × S", page)
        self.assertIn("- B111 at X_B0 = X_b +0.05 m × S, scale 20: 40.0 mm against 50.0 mm at scale 1, -20.0 %", page)
        self.assertIn("- 2 of 2 pairs that slide at both scales within 25 %", page)
        self.assertIn("- B111, scale 1: 100.0 mm at X_B0 = X_b +0 m × S, 50.0 mm at X_B0 = X_b +0.05 m × S", page)
        self.assertIn("- B211 moved less than B111 at 2 of 2 positions", page)
        self.assertNotIn("placed similarly", page)
        write(os.path.join(self.root, "study.xml"),
              STUDY.replace('ratios="1.0 1.05"', 'offsets="0 0.05" place="similar"'))
        self.assertIn("- placed similarly (`place=\"similar\"`): at scale S the boulders sit at S times", self.report())

    def test_bad_input_is_one_line(self):
        os.remove(os.path.join(self.dir, "breaking.csv"))
        r = self.run_script()
        self.assertEqual(r.returncode, 2)
        self.assertEqual(r.stderr.strip().count("\n"), 0, r.stderr)
        self.assertIn("breaking.csv: missing (run `surge campaign` first)", r.stderr)
        write(os.path.join(self.root, "study.xml"), STUDY.replace('<scales values="1 20"/>', "<scales/>"))
        r = self.run_script()
        self.assertEqual(r.returncode, 2)
        self.assertIn("study.xml: <scales>: an attribute is missing or not a number", r.stderr)


if __name__ == "__main__":
    unittest.main()
