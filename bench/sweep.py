#!/usr/bin/env python3
"""The quality-vs-speed sweep: every filter at 1 spp and supersampled point/bilinear, against a reference.

For each scene: a high-sample reference (the tracer caches it under out/refs/), then each configuration
rendered `--runs` times (the render time is the renderer's own, from `--stats`, so process start and scene
load are not counted; the median is kept), compared with `tracer compare --json` (RMSE, PSNR, SSIM) and with
FLIP (flip-evaluator, LDR, on the sRGB PNGs). One CSV per scene goes to bench/results/.

Every task is keyed by its inputs (scene file bytes, options, tracer binary), and its result stored under
that key, so a rerun repeats no finished work and a changed input invalidates only what it touches.

With --dask (or DASK_SCHEDULER: "local" for a LocalCluster on this machine, or a scheduler's address) the
references are rendered as tiles and the configurations measured as tasks on Dask (bench/scale_out.py);
"none" keeps everything in this process. --smoke stays in this process unless --dask is given.
"""
import argparse
import csv
import hashlib
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# The scenes of the sweep, and the smoke subset CI runs.
SCENES = ["checker-plane", "tunnel", "zone-plate", "mirror-sphere", "default", "gltf-box-textured"]
SMOKE_SCENES = ["checker-plane"]
SUPERSAMPLED = ["point", "bilinear"]
SUPERSAMPLE_SPP = [1, 4, 16, 64]
# Footprint filters also rendered with --samples centred (each footprint its stratum's pre-image).
CENTRED_FILTERS = ["trilinear", "aniso", "ewa", "sat", "oiio-aniso"]
# The pyramid low-pass filters (--mip-filter), each with trilinear and ewa, on the scenes that show them best.
MIP_SCENES = ["zone-plate", "checker-plane"]
MIP_FILTERS = ["box", "tent", "lanczos3", "kaiser"]
MIP_TEXTURE_FILTERS = ["trilinear", "ewa"]
MIP_BUILD_SIZE = 2048  # the noise texture whose structures' build time is measured, per megapixel
# The film's Gaussian pixel filter (tracer/scene/pixel_filter.h), with its own reference: point supersampling, and
# the footprint filters with one sample at each pixel centre (ewa then uses the kernel matching the filter).
GAUSSIAN_CONFIGS = ([("point", s, "box", "jittered", "gaussian") for s in SUPERSAMPLE_SPP] +
                    [(f, 1, "box", "centred", "gaussian") for f in ("ewa", "aniso", "trilinear", "sat")] +
                    [("ewa", 1, "box", "jittered", "gaussian")])
SMOKE_GAUSSIAN_CONFIGS = [("point", 4, "box", "jittered", "gaussian"), ("ewa", 1, "box", "centred", "gaussian")]


def run(cmd, **kw):
    proc = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if proc.returncode != 0:
        sys.exit(f"sweep: command failed ({proc.returncode}): {' '.join(map(str, cmd))}\n{proc.stderr}")
    return proc.stdout


def input_key(tracer_key, *parts):
    """The key of a task: a hash of the tracer binary's hash and everything else the result depends on."""
    return hashlib.sha256("|".join(map(str, (tracer_key,) + parts)).encode()).hexdigest()[:20]


def write_atomic(path, text):
    """A complete file or none: written under a name of its own, then renamed over `path`."""
    tmp = Path(path).with_name(f".{Path(path).name}.{os.getpid()}.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def file_hash(*paths):
    h = hashlib.sha256()
    for p in paths:
        h.update(Path(p).read_bytes())
    return h.hexdigest()[:16]


class Sweep:
    def __init__(self, args):
        self.tracer = str(Path(args.tracer).resolve())
        self.res = args.res
        self.runs = args.runs
        self.ref_spp = args.ref_spp
        self.threads = args.threads
        self.out = Path(args.out)
        self.work = ROOT / "out" / "bench"
        self.cache = self.work / "cache"
        self.cache.mkdir(parents=True, exist_ok=True)
        self.tracer_key = file_hash(self.tracer)
        self.smoke = args.smoke
        self.client = None  # a Dask client when the sweep runs on a cluster (main sets it)
        self.tiles = args.tiles

    def __getstate__(self):
        # A task carries the sweep's settings to a worker, not the client that sent it.
        return {k: (None if k == "client" else v) for k, v in self.__dict__.items()}

    def mip_build_times(self):
        """Build time of the pyramid and rip-map with each --mip-filter on one noise texture, in ms per
        megapixel of level 0 (median of the runs), from `tracer texinfo --json`."""
        import numpy as np
        import matplotlib.pyplot as plt
        tex = self.work / f"noise-{MIP_BUILD_SIZE}.png"
        if not tex.exists():
            rng = np.random.default_rng(7)
            plt.imsave(tex, rng.random((MIP_BUILD_SIZE, MIP_BUILD_SIZE, 3)))
        mpix = MIP_BUILD_SIZE * MIP_BUILD_SIZE / 1e6
        rows = []
        for mip in MIP_FILTERS:
            times = {}
            for _ in range(self.runs):
                info = json.loads(run([self.tracer, "texinfo", str(tex), "--json", "--mip-filter", mip]))
                for s in info["structures"]:
                    if s["name"] in ("pyramid", "rip-map"):  # what --mip-filter changes
                        times.setdefault(s["name"], []).append(s["build_ms"])
            for structure, t in times.items():
                rows.append({"mip_filter": mip, "structure": structure, "size": MIP_BUILD_SIZE,
                             "build_ms_median": statistics.median(t), "ms_per_mpix": statistics.median(t) / mpix})
                print(f"  build {structure:10s} {mip:8s} {statistics.median(t) / mpix:8.2f} ms/MP", flush=True)
        return rows

    def filters(self):
        listing = json.loads(run([self.tracer, "filters", "--json"]))
        # The peer filters are in the sweep like any other; the per-lookup reference is not a 1-spp filter.
        return [f["name"] for f in listing if f["name"] != "reference"]

    def key(self, *parts):
        return input_key(self.tracer_key, *parts)

    def measure_key(self, scene_path, filt, spp, mip, samples, pixel="box"):
        parts = (file_hash(scene_path), filt, spp, mip, samples, self.res, self.runs, self.ref_spp, self.threads)
        return self.key(*parts) if pixel == "box" else self.key(*parts, pixel)

    def reference(self, scene_path, pixel="box"):
        suffix = "" if pixel == "box" else f"-{pixel}"
        out = self.work / scene_path.stem / f"reference-{self.res}-{self.ref_spp}{suffix}.exr"
        out.parent.mkdir(parents=True, exist_ok=True)
        png = out.with_suffix(".png")
        if self.client and (not out.exists() or not png.exists()):
            import scale_out
            scale_out.tiled_reference(self.client, self.tracer, scene_path, self.res, self.ref_spp, self.tiles,
                                      [out, png], self.work, self.threads, ["--pixel-filter", pixel])
        elif not out.exists() or not png.exists():
            run([self.tracer, "render", str(scene_path), "--reference", "--spp", str(self.ref_spp), "--res", self.res,
                 "--pixel-filter", pixel, "--threads", str(self.threads), "-o", str(out), "-o", str(png)])
        return out, png

    def measure(self, scene_path, ref_exr, ref_png, filt, spp, mip="box", samples="jittered", pixel="box"):
        key = self.measure_key(scene_path, filt, spp, mip, samples, pixel)
        cached = self.cache / f"{key}.json"
        if cached.exists():
            return json.loads(cached.read_text())
        stem = self.work / scene_path.stem / (f"{filt}-{spp}spp" + ("" if mip == "box" else f"-{mip}") +
                                              ("" if samples == "jittered" else f"-{samples}") +
                                              ("" if pixel == "box" else f"-{pixel}"))
        exr, png, stats_file = stem.with_suffix(".exr"), stem.with_suffix(".png"), stem.with_suffix(".stats.json")
        times, stats = [], None
        for _ in range(self.runs):
            run([self.tracer, "render", str(scene_path), "--filter", filt, "--spp", str(spp), "--res", self.res,
                 "--threads", str(self.threads), "--mip-filter", mip, "--samples", samples, "--pixel-filter", pixel, "-o", str(exr), "-o", str(png),
                 "--stats", str(stats_file)])
            stats = json.loads(stats_file.read_text())
            times.append(stats["render_ms"])
        heat = stem.parent / f"{stem.name}-heat.png"
        cmp = json.loads(run([self.tracer, "compare", str(exr), str(ref_exr), "--json", "--heatmap", str(heat)]))
        row = {
            "scene": scene_path.stem, "filter": filt, "spp": spp, "mip_filter": mip, "samples": samples, "pixel_filter": pixel,
            "res": self.res,
            "render_ms_median": statistics.median(times), "render_ms_runs": ";".join(f"{t:.3f}" for t in times),
            "mrays_per_s": stats["rays"] / (statistics.median(times) * 1e3),
            "texture_bytes": stats["texture_bytes"], "texture_base_bytes": stats["texture_base_bytes"],
            "memory_ratio": stats["texture_bytes"] / stats["texture_base_bytes"] if stats["texture_base_bytes"] else 0.0,
            "rmse": cmp["rmse"], "psnr_db": cmp["psnr_db"] if cmp["psnr_db"] is not None else float("inf"),
            "ssim": cmp["ssim"], "flip": self.flip(ref_png, png),
            "image": str(png.relative_to(ROOT)), "heatmap": str(heat.relative_to(ROOT)),
        }
        write_atomic(cached, json.dumps(row))
        return row

    def flip(self, ref_png, test_png):
        import flip_evaluator
        _, mean, _ = flip_evaluator.evaluate(str(ref_png), str(test_png), "LDR")
        return float(mean)

    def scene(self, name, filters):
        scene_path = ROOT / "scenes" / f"{name}.json"
        if not scene_path.exists():
            print(f"sweep: skipping {name}: {scene_path} does not exist", file=sys.stderr)
            return []
        configs = [(f, 1, "box", "jittered", "box") for f in filters]
        configs += [(f, s, "box", "jittered", "box") for f in SUPERSAMPLED for s in SUPERSAMPLE_SPP if s > 1]
        configs += [(f, 1, "box", "centred", "box") for f in CENTRED_FILTERS if f in filters]
        if name in MIP_SCENES and not self.smoke:
            configs += [(f, 1, m, "jittered", "box") for f in MIP_TEXTURE_FILTERS for m in MIP_FILTERS if m != "box"]
        configs += SMOKE_GAUSSIAN_CONFIGS if self.smoke else GAUSSIAN_CONFIGS
        refs = {pixel: self.reference(scene_path, pixel) for pixel in sorted({c[4] for c in configs})}
        rows = []
        if self.client:
            import scale_out
            measured = scale_out.gather(self.client, [
                (f"measure-{self.measure_key(scene_path, *c)}", self.measure, (scene_path, *refs[c[4]], *c))
                for c in configs], name)
        for i, (filt, spp, mip, samples, pixel) in enumerate(configs):
            row = measured[i] if self.client else self.measure(scene_path, *refs[pixel], filt, spp, mip, samples, pixel)
            print(f"  {name:14s} {filt:15s} {spp:3d} spp {mip:8s} {samples:8s} {pixel:8s} {row['render_ms_median']:9.2f} ms  "
                  f"PSNR {row['psnr_db']:6.2f} dB  SSIM {row['ssim']:.4f}  FLIP {row['flip']:.4f}", flush=True)
            rows.append(row)
        return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tracer", default=str(ROOT / "build" / "cli" / "tracer"))
    ap.add_argument("--scenes", default=",".join(SCENES))
    ap.add_argument("--smoke", action="store_true", help="one scene, small image, one run: the CI check")
    ap.add_argument("--res", default="256x256")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--ref-spp", type=int, default=1024)
    ap.add_argument("--threads", type=int, default=os.cpu_count())
    ap.add_argument("--out", default=str(ROOT / "bench" / "results"))
    ap.add_argument("--dask", default=None,
                    help="local (a LocalCluster), a scheduler address, or none (default: none with --smoke, "
                         "else DASK_SCHEDULER, else local)")
    ap.add_argument("--tiles", type=int, default=4, help="windows per reference on Dask")
    args = ap.parse_args()
    if args.dask is None:
        args.dask = "none" if args.smoke else os.environ.get("DASK_SCHEDULER") or "local"
    if args.dask != "none" and "--threads" not in sys.argv:
        args.threads = 1  # one tracer thread per task: a worker process per core keeps every core busy
    scenes = args.scenes.split(",")
    if args.smoke:
        scenes, args.res, args.runs, args.ref_spp = SMOKE_SCENES, "48x48", 1, 256
    sweep = Sweep(args)
    if args.dask != "none":
        import scale_out
        sweep.client = scale_out.connect(args.dask)
    filters = sweep.filters()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for name in scenes:
        rows = sweep.scene(name, filters)
        if not rows:
            continue
        suffix = "-smoke" if args.smoke else ""
        with open(out / f"{name}{suffix}.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
        print(f"sweep: wrote {out / f'{name}{suffix}.csv'}")
    if not args.smoke:
        rows = sweep.mip_build_times()
        with open(out / "mip-build.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
        print(f"sweep: wrote {out / 'mip-build.csv'}")
    if sweep.client:
        cluster = sweep.client.cluster  # None for a remote scheduler, which keeps running
        sweep.client.close()
        if cluster:
            cluster.close()


if __name__ == "__main__":
    main()
