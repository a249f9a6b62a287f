#!/usr/bin/env python3
"""The bench's renders and tiled references as tasks on Dask distributed.

A tiled reference splits the image into N windows, renders each with `tracer render --crop` as one task,
and assembles them with `tracer merge`, which refuses gaps, overlaps and parts of different renders. A
pixel depends only on (seed, x, y, sample), so the merged image is the single full render's bits.

Scheduler: "local" (the default) starts a LocalCluster of worker processes, one per core with one thread
each (every task is one `tracer` process, rendering with --threads 1, so N tasks keep N cores busy);
anything else is a scheduler address such as tcp://host:8786 (`dask scheduler` / `dask worker`, see
docs/scale-out.md). Workers run `tracer` and read scenes at the paths the client names, and write their
files there: on a cluster that means the same checkout on a shared file system.

Every task is keyed by its inputs (the tracer binary's hash, the scene file's hash, the options and the
window: sweep.py's input key), and its file is stored under that key. A task whose file exists returns at
once, so a rerun repeats no finished work; a task writes to a name of its own and renames it into place
only when complete, so a worker lost mid-task (Dask reruns the task elsewhere) leaves at most a stray
temporary file, never a partial result under the final name.

    python bench/scale_out.py reference scenes/checker-plane.json --res 256x256 --spp 1024 --tiles 4 \\
        -o out/checker-ref.exr [--scheduler tcp://host:8786] [--workers 2]
"""
import argparse
import ctypes
import hashlib
import os
import signal
import socket
import subprocess
import sys
import time
import uuid
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from sweep import ROOT, file_hash, input_key  # noqa: E402  (the sweep's input key, not a second one)


def connect(scheduler="local", workers=None):
    """A Dask client: a LocalCluster of `workers` processes (default: one per core) for "local", else the
    scheduler at that address. Functions of this module travel to workers by value, so remote workers do
    not need bench/ on their Python path (they need dask, distributed and `tracer`)."""
    import cloudpickle
    from dask.distributed import Client, LocalCluster
    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    if scheduler in ("", "local"):
        cluster = LocalCluster(n_workers=workers or os.cpu_count(), threads_per_worker=1, processes=True,
                               dashboard_address=None)
        return Client(cluster)
    return Client(scheduler)


def _die_with_parent():
    # A worker killed mid-task must not leave its tracer running on: the kernel kills the child when the
    # thread that started it dies (that thread is blocked waiting for the child until then).
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except OSError:
        pass


def run_tracer(argv, outputs):
    """Runs `argv -o T1 -o T2 ...` with a temporary name T per output and renames each into place when the
    command succeeded. Returns at once, doing nothing, when every output already exists."""
    outs = [Path(o) for o in outputs]
    if all(o.exists() for o in outs):
        return {"cached": True, "seconds": 0.0, "host": socket.gethostname()}
    tag = uuid.uuid4().hex[:12]
    tmps = [o.with_name(f".{o.stem}.task-{tag}{o.suffix}") for o in outs]
    cmd = [str(a) for a in argv]
    for t in tmps:
        t.parent.mkdir(parents=True, exist_ok=True)
        cmd += ["-o", str(t)]
    start = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True, preexec_fn=_die_with_parent)
    if proc.returncode != 0:
        for t in tmps:
            t.unlink(missing_ok=True)
        raise RuntimeError(f"command failed ({proc.returncode}): {' '.join(cmd)}\n{proc.stderr}")
    for t, o in zip(tmps, outs):
        os.replace(t, o)
    return {"cached": False, "seconds": time.monotonic() - start, "host": socket.gethostname()}


def gather(client, tasks, label):
    """Submits tasks [(key, function, args)] under their keys, prints one line per finished task, and
    returns the results in task order. A task that raises is retried twice (a lost worker's task is
    rescheduled by Dask itself); a third failure stops the run with its error."""
    from dask.distributed import as_completed
    futures = [client.submit(fn, *args, key=key, retries=2) for key, fn, args in tasks]
    index = {f.key: i for i, f in enumerate(futures)}
    results, done = [None] * len(futures), 0
    for future in as_completed(futures):
        i = index[future.key]
        results[i] = future.result()
        done += 1
        r = results[i] if isinstance(results[i], dict) else {}
        how = " (cached)" if r.get("cached") else f" ({r['seconds']:.2f} s on {r['host']})" if "host" in r else ""
        print(f"scale-out: {label} [{done}/{len(futures)}] {tasks[i][0]}{how}", flush=True)
    return results


def windows(width, height, n):
    """n windows (x0, y0, x1, y1) covering width x height exactly: a grid of rows x cols = n with cols the
    divisor of n nearest sqrt(n) (4 -> 2x2, 6 -> 2x3, a prime -> n rows), edges at i * size // count."""
    cols = max(c for c in range(1, n + 1) if n % c == 0 and c * c <= n)
    rows = n // cols
    if width >= height:
        rows, cols = cols, rows  # more columns than rows on a wide image
    xs = [i * width // cols for i in range(cols + 1)]
    ys = [j * height // rows for j in range(rows + 1)]
    return [(xs[i], ys[j], xs[i + 1], ys[j + 1]) for j in range(rows) for i in range(cols)
            if xs[i + 1] > xs[i] and ys[j + 1] > ys[j]]


def tiled_render(client, tracer, scene, res, tiles, outputs, work, options=(), threads=1):
    """Renders `scene` at `res` ("WxH") with `options` (e.g. ["--reference", "--spp", "1024"]) as `tiles`
    windows on the cluster, keeps each part under work/parts/<key>.exr, and merges them into `outputs`.
    Returns the parts' paths."""
    tracer, scene, work = str(Path(tracer).resolve()), Path(scene).resolve(), Path(work)
    width, height = (int(v) for v in res.lower().split("x"))
    tracer_key, scene_key = file_hash(tracer), file_hash(scene)
    tasks, parts = [], []
    for w in windows(width, height, tiles):
        crop = ",".join(map(str, w))
        key = input_key(tracer_key, "crop", scene_key, res, crop, *options)
        part = work / "parts" / f"{key}.exr"
        argv = [tracer, "render", str(scene), "--res", res, "--threads", str(threads), "--crop", crop, *options]
        # The Dask key adds the part's path: the same tile kept in another folder is another task.
        where = hashlib.sha256(str(part).encode()).hexdigest()[:8]
        tasks.append((f"tile-{key}-{where}", run_tracer, (argv, [str(part)])))
        parts.append(part)
    gather(client, tasks, f"{scene.stem} {res}")
    proc = subprocess.run([tracer, "merge", *map(str, parts), *sum((["-o", str(o)] for o in outputs), [])],
                          capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"tracer merge failed ({proc.returncode}):\n{proc.stderr}")
    return parts


def tiled_reference(client, tracer, scene, res, spp, tiles, outputs, work, threads=1, extra=()):
    """The high-sample reference (`render --reference --spp spp`, then `extra` options) as `tiles` windows
    merged into outputs."""
    return tiled_render(client, tracer, scene, res, tiles, outputs, work, ["--reference", "--spp", str(spp), *extra],
                        threads)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    ref = sub.add_parser("reference", help="a tiled reference render, merged")
    ref.add_argument("scene")
    ref.add_argument("--res", default="256x256")
    ref.add_argument("--spp", type=int, default=1024)
    ref.add_argument("--tiles", type=int, default=4)
    ref.add_argument("-o", "--output", action="append", required=True)
    ref.add_argument("--scheduler", default=os.environ.get("DASK_SCHEDULER") or "local")
    ref.add_argument("--workers", type=int, default=None, help="LocalCluster size (default: one per core)")
    ref.add_argument("--threads", type=int, default=1, help="tracer threads per task")
    ref.add_argument("--tracer", default=str(ROOT / "build" / "cli" / "tracer"))
    ref.add_argument("--work", default=str(ROOT / "out" / "bench"), help="folder of the parts (keyed by inputs)")
    args = ap.parse_args()
    start = time.monotonic()
    client = connect(args.scheduler, args.workers)
    try:
        ready = time.monotonic()
        nworkers = len(client.scheduler_info()["workers"])
        tiled_reference(client, args.tracer, args.scene, args.res, args.spp, args.tiles, args.output, args.work,
                        args.threads)
        end = time.monotonic()
    finally:
        cluster = client.cluster  # the LocalCluster this run started; None for a remote scheduler
        client.close()
        if cluster:
            cluster.close()
    print(f"scale-out: reference {args.res} {args.spp} spp in {args.tiles} tiles on {nworkers} workers: "
          f"{end - ready:.2f} s rendering and merging (+{ready - start:.2f} s cluster start) -> "
          f"{', '.join(args.output)}", flush=True)


if __name__ == "__main__":
    main()
