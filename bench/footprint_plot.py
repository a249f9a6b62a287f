#!/usr/bin/env python3
"""The tilted-plane plot of docs/footprints.md: level error against the plane's tilt for each footprint
method, from the CSV the footprint-accuracy report writes:

    TT_FOOTPRINT_CSV=footprints.csv <build>/tests/tracer_tests --gtest_filter='FootprintAccuracyReport.*'
    <venv>/bin/python bench/footprint_plot.py footprints.csv [docs/img/footprints/tilt_level_error.png]

Left: the level a trilinear lookup reads (the major axis); right: the level an anisotropic lookup reads
(the minor axis). Solid lines are medians over the 32 x 32 image, dashed ones 99th percentiles."""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
METHODS = ["differentials", "cones", "cones-aniso"]


def tilt_rows(path):
    """method -> sorted [(angle, row)] of the facing and tilted planes."""
    out = {m: [] for m in METHODS}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            name = row["case"]
            if name == "facing-plane":
                angle = 0.0
            elif name.startswith("tilted-"):
                angle = float(name.split("-")[1])
            else:
                continue
            out[row["method"]].append((angle, row))
    return {m: sorted(v, key=lambda r: r[0]) for m, v in out.items()}


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: footprint_plot.py FOOTPRINTS.csv [OUT.png]")
    out = Path(sys.argv[2]) if len(sys.argv) > 2 else ROOT / "docs" / "img" / "footprints" / "tilt_level_error.png"
    rows = tilt_rows(sys.argv[1])
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, key, title in ((axes[0], "level", "level read by trilinear (major axis)"),
                           (axes[1], "minor", "level read by an anisotropic filter (minor axis)")):
        for m, style in zip(METHODS, ("o", "s", "^")):
            angles = [a for a, _ in rows[m]]
            med = [float(r[key + "_median"]) for _, r in rows[m]]
            p99 = [float(r[key + "_p99"]) for _, r in rows[m]]
            line, = ax.plot(angles, med, marker=style, label=f"{m} median")
            ax.plot(angles, p99, linestyle="--", color=line.get_color(), label=f"{m} p99")
        ax.set_title(title)
        ax.set_xlabel("tilt of the plane (degrees)")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("|level error| (levels)")
    axes[1].legend(fontsize=8)
    fig.suptitle("Footprint level error on a tilted plane, 32 x 32 pixels, 512^2 texture")
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=100)
    print(out)


if __name__ == "__main__":
    main()
