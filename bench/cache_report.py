#!/usr/bin/env python3
"""The cache-behaviour section of docs/benchmarks.md (and the table of docs/cache.md).

Reads bench/results/cache/: filters_bench.json (Google Benchmark: lookups/s and the counting-mode
counters reads/lookup, lines/lookup of the lookups/ and lookups-tiled/ rows, one thread) and misses.csv
(bench/cache_measure.sh: simulated D1 and LL read misses per lookup on a fixed workload). Draws the
misses against anisotropy plot. Run alone, prints the markdown."""
import csv
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CACHE = ROOT / "bench" / "results" / "cache"
TABLE_FILTERS = ["trilinear", "ripmap", "sat", "aniso", "ewa"]
PLOT_FILTERS = ["trilinear", "ripmap", "sat", "aniso", "ewa"]


def bench_rows():
    """(filter, set, layout) -> {rate, reads, lines} from the medians (or single runs) of filters_bench."""
    path = CACHE / "filters_bench.json"
    if not path.exists():
        return {}
    out = {}
    for b in json.loads(path.read_text()).get("benchmarks", []):
        if b.get("aggregate_name") not in (None, "median"):
            continue
        name = b.get("run_name", b["name"])
        if "threads:2" in name:
            continue
        parts = name.split("/")
        if parts[0] not in ("lookups", "lookups-tiled"):
            continue
        layout = "tiled" if parts[0] == "lookups-tiled" else "row"
        out[(parts[1], parts[2], layout)] = {"rate": b.get("items_per_second"), "reads": b.get("reads/lookup"),
                                             "lines": b.get("lines/lookup")}
    return out


def miss_rows():
    path = CACHE / "misses.csv"
    if not path.exists():
        return {}
    with open(path) as f:
        return {(r["filter"], r["set"], r["layout"]): r for r in csv.DictReader(f)}


def fmt(v, spec):
    return "–" if v is None else format(float(v), spec)


def table(bench, misses):
    lines = ["| filter | set | layout | reads/lookup | lines/lookup | D1 misses/lookup | LL misses/lookup | "
             "instr./lookup | lookups/s |", "|---|---|---|---:|---:|---:|---:|---:|---:|"]
    for f in TABLE_FILTERS:
        for s in ("plane", "shuffled"):
            for layout in ("row", "tiled"):
                b, m = bench.get((f, s, layout)), misses.get((f, s, layout))
                if not b and not m:
                    continue
                b = b or {}
                m = m or {}
                rate = b.get("rate")
                lines.append(f"| {f} | {s} | {layout} | {fmt(b.get('reads'), '.1f')} | {fmt(b.get('lines'), '.2f')} | "
                             f"{fmt(m.get('d1_read_misses_per_lookup'), '.2f')} | "
                             f"{fmt(m.get('ll_read_misses_per_lookup'), '.3f')} | "
                             f"{fmt(m.get('instructions_per_lookup'), '.0f')} | "
                             f"{'–' if rate is None else f'{rate / 1e6:.2f} M'} |")
    return lines


def plot(misses, out_png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4), dpi=100)
    for i, f in enumerate(PLOT_FILTERS):
        pts = sorted((int(s[5:]), float(r["d1_read_misses_per_lookup"]))
                     for (ff, s, layout), r in misses.items() if ff == f and s.startswith("ratio") and layout == "row")
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=f, color=f"C{i}")
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("anisotropy (major / minor; minor axis 2 texels)")
    ax.set_ylabel("simulated L1D read misses per lookup")
    ax.set_title("Cache misses against anisotropy (1024² texture, random uv)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    out_png.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(out_png)
    plt.close(fig)
    return out_png


def cache_section(docs_dir):
    """Markdown lines for docs/benchmarks.md, [] when nothing was measured."""
    bench, misses = bench_rows(), miss_rows()
    if not bench and not misses:
        return []
    md = ["## Cache behaviour", "",
          "From `bench/results/cache/` (`bench/cache_measure.sh`; see docs/cache.md for the method). reads and "
          "lines: texel or table-node reads and distinct 64-byte lines per lookup, counted; misses: valgrind's "
          "cache simulation of this machine's caches on the lookups_simulated first lookups of the workload "
          "(misses.csv); lookups/s: one thread.", ""]
    md += table(bench, misses)
    if any(s.startswith("ratio") for (_, s, _) in misses):
        png = plot(misses, docs_dir / "img" / "bench" / "cache-misses-anisotropy.png")
        md += ["", f"![misses against anisotropy]({png.relative_to(docs_dir)})", ""]
    return md


if __name__ == "__main__":
    print("\n".join(cache_section(ROOT / "docs")))
