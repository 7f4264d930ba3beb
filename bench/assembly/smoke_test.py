#!/usr/bin/python3
"""Smoke test of the assembly benchmark driver (ctest ``bench-assembly-smoke``).

Runs ``oversea_assembly_bench --cells 150000`` once and checks its JSON for what
must hold at any size, so the benchmark cannot rot into measuring a broken
assembly: bodies cut holes where they should (in the background, the hull in
the sail grid, the sail and sphere in the hull grid), finer grids cut holes
in coarser ones, every grid takes values from another grid, orphans stay within the limit, the
counts add up, and the hinted re-assembly after the small motion agrees with
the full assembly and with an unhinted one of the moved grids.  Times are
printed, never asserted (bench/README.md: no timed tests).

usage: smoke_test.py PATH/TO/oversea_assembly_bench [--cells N] [unittest options]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import unittest

MAX_ORPHANS = 0
# The motion moves each body by 0.1 background cell, so a few fringe cells
# change sides; the receptor count may change by this fraction.
RECEPTOR_TOLERANCE = 0.02
# Cells on a face shared by two donor candidates may be located in either;
# hints must not change more statuses than this fraction.
STATUS_TOLERANCE = 1e-3

# Below about 100 k cells the body grids are less than three background cells
# deep, the fringe about the holes their bodies cut reaches their outer
# boundaries, and a few orphans appear at some sizes (bench/README.md); 150 k
# sits in the middle of the sizes found clean and runs in about 2 s.
ARGS = argparse.Namespace(driver=None, cells=150000)


class AssemblyBenchSmoke(unittest.TestCase):
    result: dict = {}

    @classmethod
    def setUpClass(cls):
        cmd = [ARGS.driver, "--cells", str(ARGS.cells), "--max-orphans", str(MAX_ORPHANS)]
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=100)
        sys.stderr.write(p.stderr)
        if p.returncode != 0:
            raise AssertionError(f"{' '.join(cmd)} exited with {p.returncode}: {p.stderr.strip()}")
        cls.result = json.loads(p.stdout)

    def grid(self, assembly: str, name: str) -> dict:
        for g in self.result[assembly]["grids"]:
            if g["name"] == name:
                return g
        self.fail(f"no grid '{name}' in {assembly}")

    def test_size(self):
        r = self.result
        self.assertGreaterEqual(r["n_grids"], 4)
        self.assertLess(abs(r["cells"] - ARGS.cells), 0.1 * ARGS.cells)
        self.assertEqual(sum(r["cells_per_grid"].values()), r["cells"])

    def test_counts_add_up(self):
        for assembly in ("full", "reassembly"):
            for g in self.result[assembly]["grids"]:
                with self.subTest(assembly=assembly, grid=g["name"]):
                    self.assertEqual(g["field"] + g["receptor"] + g["hole"] + g["orphan"],
                                     g["cells"])
                    self.assertLessEqual(g["body_hole"], g["hole"])

    def test_bodies_cut_holes(self):
        for assembly in ("full", "reassembly"):
            with self.subTest(assembly=assembly):
                bg = self.grid(assembly, "background")
                self.assertGreater(bg["body_hole"], 0, "no background cell inside a body")
                self.assertGreater(self.grid(assembly, "sail")["body_hole"], 0,
                                   "the hull cut no hole in the sail grid")
                self.assertGreater(self.grid(assembly, "hull")["body_hole"], 0,
                                   "neither the sail nor the sphere cut a hole in the hull grid")
                grids = self.result[assembly]["grids"]
                self.assertGreater(sum(g["hole"] - g["body_hole"] for g in grids), 0,
                                   "no cell was cut by a finer grid (implicit hole cutting)")

    def test_every_grid_receives(self):
        for g in self.result["full"]["grids"]:
            with self.subTest(grid=g["name"]):
                self.assertGreater(g["receptor"], 0)
                self.assertGreater(g["field"], 0)

    def test_orphans_within_limit(self):
        for assembly in ("full", "reassembly", "unhinted_after_motion"):
            with self.subTest(assembly=assembly):
                self.assertLessEqual(self.result[assembly]["orphans"], MAX_ORPHANS)

    def test_reassembly_agrees(self):
        full = self.result["full"]["receptors"]
        moved = self.result["reassembly"]["receptors"]
        self.assertGreater(self.result["motion"]["moved_grids"], 0)
        self.assertLessEqual(abs(moved - full), RECEPTOR_TOLERANCE * full,
                             f"receptors {full} before the motion, {moved} after")
        differences = self.result["hinted_vs_unhinted_status_differences"]
        self.assertLessEqual(differences, STATUS_TOLERANCE * self.result["cells"])
        self.assertLessEqual(abs(moved - self.result["unhinted_after_motion"]["receptors"]),
                             differences)

    def test_report(self):
        r = self.result
        print(f"\n{r['cells']} cells: full {r['full']['s_per_mcell']:.3f} s/M cells, "
              f"re-assembly {r['reassembly']['s_per_mcell']:.3f} s/M cells", file=sys.stderr)
        for key in ("s_per_mcell", "seconds"):
            self.assertGreater(r["full"][key], 0)
            self.assertGreater(r["reassembly"][key], 0)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("driver", help="path of the oversea_assembly_bench binary")
    p.add_argument("--cells", type=int, default=ARGS.cells, help="cells to run (default 150000)")
    a, rest = p.parse_known_args()
    ARGS.driver, ARGS.cells = a.driver, a.cells
    prog = unittest.main(argv=[sys.argv[0], "-v", *rest], exit=False)
    return 0 if prog.result.wasSuccessful() else 1


if __name__ == "__main__":
    sys.exit(main())
