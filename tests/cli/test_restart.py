"""Checkpoint and restart: a run stopped at a checkpoint and restarted with
`--restart` continues bit for bit (history.csv identical to the run that went
straight through writing the same checkpoints), on 1 and on 2 ranks; and a
restart that cannot work says why."""
import json
import pathlib
import shutil
import tempfile
import unittest

from test_cli import SOURCE, run

CASE = SOURCE / "cases/verification/cylinder-re100.yaml"
COARSE = ["grids.cylinder.generator.n_around=32", "grids.cylinder.generator.growth_ratio=1.2"]


class RestartTest(unittest.TestCase):
    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix="oversea-restart-"))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def oversea(self, out, *sets, restart=None, ranks=None):
        args = ["run", CASE, "--out", self.tmp / out]
        for s in COARSE + list(sets):
            args += ["--set", s]
        if restart:
            args += ["--restart", self.tmp / restart]
        return run(*args, mpi_ranks=ranks)

    def check_bit_for_bit(self, ranks):
        straight = self.oversea("straight", "time.steps=30", "output.checkpoint_interval=15", ranks=ranks)
        self.assertEqual(straight.returncode, 0, straight.stderr)
        first = self.oversea("first", "time.steps=15", ranks=ranks)
        self.assertEqual(first.returncode, 0, first.stderr)
        checkpoint = json.loads((self.tmp / "first/checkpoint/checkpoint.json").read_text())
        self.assertEqual(checkpoint["step"], 15)
        self.assertEqual(checkpoint["ranks"], ranks or 1)
        second = self.oversea("second", "time.steps=30", restart="first", ranks=ranks)
        self.assertEqual(second.returncode, 0, second.stderr)
        self.assertIn("restart from", second.stdout)
        a = (self.tmp / "straight/history.csv").read_text().splitlines()
        b = (self.tmp / "second/history.csv").read_text().splitlines()
        self.assertEqual(len(a), 31)
        # Every row, the restarted steps 16-30 included, to the last digit.
        self.assertEqual(a, b)
        s = json.loads((self.tmp / "second/summary.json").read_text())
        self.assertEqual(s["flow"]["steps"], 30)
        self.assertIn("restarted_from", s)

    def test_restart_continues_bit_for_bit(self):
        self.check_bit_for_bit(None)

    def test_restart_continues_bit_for_bit_on_two_ranks(self):
        self.check_bit_for_bit(2)

    def test_restart_without_checkpoint_names_the_file(self):
        (self.tmp / "empty").mkdir()
        r = self.oversea("out", "time.steps=4", restart="empty")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn(str(self.tmp / "empty/checkpoint/checkpoint.json"), r.stderr)
        self.assertIn("cannot be read", r.stderr)

    def test_restart_on_another_rank_count_is_refused(self):
        first = self.oversea("first", "time.steps=2")
        self.assertEqual(first.returncode, 0, first.stderr)
        r = self.oversea("second", "time.steps=4", restart="first", ranks=2)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("written on 1 rank(s); restart it on the same number (this run has 2)", r.stderr)

    def test_restart_of_another_grid_is_refused(self):
        first = self.oversea("first", "time.steps=2")
        self.assertEqual(first.returncode, 0, first.stderr)
        r = self.oversea("second", "time.steps=4", "grids.cylinder.generator.n_around=40", restart="first")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("another grid, resolution or partition", r.stderr)

    def test_restart_of_a_finished_run_asks_for_more_steps(self):
        first = self.oversea("first", "time.steps=3")
        self.assertEqual(first.returncode, 0, first.stderr)
        r = self.oversea("second", "time.steps=3", restart="first")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("is at step 3 and the case ends at step 3: raise time.steps", r.stderr)


if __name__ == "__main__":
    unittest.main()
