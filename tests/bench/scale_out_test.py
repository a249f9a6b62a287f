#!/usr/bin/env python3
"""bench/scale_out.py on a LocalCluster of two worker processes: a reference rendered as 4 tiles and
merged is the single-process reference bit for bit; a rerun repeats no task; and a worker killed while
rendering a tile still ends in the same bits.

Exactness is the whole claim (a pixel depends only on seed, coordinates and sample index, and merging
copies floats), so every comparison is of file bytes: any difference is a failure, there is no tolerance.
"""
import argparse
import os
import shutil
import signal
import sys
import threading
import time
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "bench"))
import scale_out  # noqa: E402

ARGS = None
SCENE = ROOT / "scenes" / "default.json"  # reads no files, has glass, a mirror and textures
RES, SPP = "96x64", 256  # ~2 s of one core in 4 tiles


def tracer_children(pid):
    """The `tracer render --crop` processes whose parent is `pid`, as {child pid: its command line}."""
    found = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            ppid = int(stat.read_text().rsplit(")", 1)[1].split()[1])
            cmd = (stat.parent / "cmdline").read_bytes().split(b"\0")
        except (OSError, ValueError, IndexError):
            continue  # the process ended while we looked
        if ppid == pid and b"--crop" in cmd:
            found[int(stat.parent.name)] = [c.decode() for c in cmd]
    return found


def run_single(tracer, out):
    import subprocess
    proc = subprocess.run([tracer, "render", str(SCENE), "--reference", "--spp", str(SPP), "--res", RES, "--no-cache",
                           "--threads", "2", "-o", str(out)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr


class ScaleOut(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.scratch = Path(ARGS.scratch)
        cls.scratch.mkdir(parents=True, exist_ok=True)
        cls.single = cls.scratch / "single.exr"
        run_single(ARGS.tracer, cls.single)
        cls.client = scale_out.connect("local", workers=2)

    @classmethod
    def tearDownClass(cls):
        cluster = cls.client.cluster
        cls.client.close()
        cluster.close()

    def fresh(self, name):
        work = self.scratch / name
        shutil.rmtree(work, ignore_errors=True)
        work.mkdir(parents=True)
        return work

    def test_four_tiles_merge_into_the_single_process_reference_and_a_rerun_renders_nothing(self):
        work = self.fresh("tiles")
        merged = work / "merged.exr"
        parts = scale_out.tiled_reference(self.client, ARGS.tracer, SCENE, RES, SPP, 4, [merged], work)
        self.assertEqual(len(parts), 4)
        self.assertEqual(merged.read_bytes(), self.single.read_bytes())
        # The rerun finds every part under its key: none is rendered again (same files, same times).
        stamps = [p.stat().st_mtime_ns for p in parts]
        again = work / "again.exr"
        self.assertEqual(scale_out.tiled_reference(self.client, ARGS.tracer, SCENE, RES, SPP, 4, [again], work), parts)
        self.assertEqual([p.stat().st_mtime_ns for p in parts], stamps)
        self.assertEqual(again.read_bytes(), self.single.read_bytes())

    def test_a_worker_killed_mid_tile_still_gives_the_same_bits(self):
        work = self.fresh("killed")
        merged = work / "merged.exr"
        failure = []

        def render():
            try:
                scale_out.tiled_reference(self.client, ARGS.tracer, SCENE, RES, SPP, 4, [merged], work)
            except Exception as e:  # reported by the assertion below
                failure.append(e)

        thread = threading.Thread(target=render)
        thread.start()
        # Wait until a worker's tracer is rendering a tile, then kill the worker process outright (SIGKILL:
        # no clean shutdown, its task lost mid-render; the tracer dies with it).
        pids = {}
        victim, tile, child = None, None, None
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and victim is None:
            pids = pids or self.client.run(os.getpid)
            for address, pid in pids.items():
                children = tracer_children(pid)
                if children:
                    child, tile = next(iter(children.items()))
                    victim = address
                    break
            time.sleep(0.02)
        self.assertIsNotNone(victim, "no worker started a tile within 30 s")
        temp = Path(tile[tile.index("-o") + 1])  # the task's own name: .<key>.task-<id>.exr
        part = temp.with_name(temp.name[1:].split(".task-")[0] + ".exr")
        os.kill(pids[victim], signal.SIGKILL)
        self.assertFalse(part.exists(), "the killed worker's tile was already finished")
        gone = time.monotonic() + 10
        while Path(f"/proc/{child}").exists() and time.monotonic() < gone:
            time.sleep(0.05)
        self.assertFalse(Path(f"/proc/{child}").exists(), "the killed worker's tracer rendered on as an orphan")
        thread.join(120)
        self.assertFalse(thread.is_alive(), "the tiled render did not finish within 120 s of the kill")
        self.assertEqual(failure, [])
        self.assertTrue(part.exists(), "the killed worker's tile was not rendered again")
        self.assertNotIn(victim, self.client.scheduler_info()["workers"], "the killed worker is still registered")
        self.assertEqual(merged.read_bytes(), self.single.read_bytes())


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--tracer", required=True)
    ap.add_argument("--scratch", required=True)
    ARGS, rest = ap.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
