#!/usr/bin/env python3
"""The cache-behaviour section of docs/benchmarks.md (and the tables of docs/cache.md).

Reads bench/results/cache/ as bench/cache_measure.sh writes it: misses.csv (per filter, set and layout:
texel reads and distinct 64-byte lines per lookup counted on the simulated lookups, valgrind's simulated
L1D and last-level read misses per lookup of the warm measured pass and of the cold warm-up pass,
instructions per lookup) and filters_bench.json (lookups/s of the same rows, one thread, medians).
Draws misses against anisotropy (the ratio1/4/16 sets) into docs/img/bench/cache-misses-anisotropy.png.

bench/report.py appends cache_section() to docs/benchmarks.md on every make bench. Run alone:
  cache_report.py            prints the section
  cache_report.py --splice   also rewrites the section in place in docs/benchmarks.md (it is the last one),
                             for a cache measurement rerun without the whole benchmark."""
import csv
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CACHE = ROOT / "bench" / "results" / "cache"
FILTERS = ["trilinear", "ripmap", "sat", "aniso", "ewa"]
SETS = ["plane", "shuffled", "ratio1", "ratio4", "ratio16"]
LAYOUTS = ["row", "tiled"]
HEADING = "## Cache behaviour"


def bench_rows():
    """((filter, set, layout) -> (lookups/s, lookups per CPU second), medians; load average (1, 5, 15 min))
    from filters_bench.json."""
    path = CACHE / "filters_bench.json"
    if not path.exists():
        return {}, None
    data = json.loads(path.read_text())
    out = {}
    for b in data.get("benchmarks", []):
        if b.get("aggregate_name") not in (None, "median"):
            continue
        parts = b.get("run_name", b["name"]).split("/")
        if parts[0] not in ("lookups", "lookups-tiled") or "threads:2" in parts:
            continue
        rate = b.get("items_per_second")
        # Per CPU second too: on a loaded machine real time includes the time other processes held the core.
        cpu_rate = rate * b["real_time"] / b["cpu_time"] if rate and b.get("cpu_time") else None
        out[(parts[1], parts[2], "tiled" if parts[0] == "lookups-tiled" else "row")] = (rate, cpu_rate)
    return out, data.get("context", {}).get("load_avg")


def miss_rows():
    path = CACHE / "misses.csv"
    if not path.exists():
        return {}
    with open(path) as f:
        return {(r["filter"], r["set"], r["layout"]): {k: float(v) for k, v in r.items()
                                                        if k not in ("filter", "set", "layout")}
                for r in csv.DictReader(f)}


def fmt(v, spec):
    return "–" if v is None else format(v, spec)


def table(rates, misses):
    lines = ["| filter | set | layout | reads | lines | L1D misses | LL misses | LL misses, cold | instructions "
             "| lookups/s |", "|---|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    for s in SETS:
        for f in FILTERS:
            for layout in LAYOUTS:
                m, rate = misses.get((f, s, layout)), rates.get((f, s, layout), (None, None))[0]
                if not m:
                    continue
                lines.append(f"| {f} | {s} | {layout} | {m['reads_per_lookup']:.1f} | {m['lines_per_lookup']:.2f} | "
                             f"{m['d1_read_misses_per_lookup']:.2f} | {m['ll_read_misses_per_lookup']:.3f} | "
                             f"{m['cold_ll_read_misses_per_lookup']:.3f} | {m['instructions_per_lookup']:.0f} | "
                             f"{'–' if rate is None else f'{rate / 1e6:.2f} M'} |")
    return lines


def tiled_table(rates, misses):
    """The tiled layout's target, row by row: tiled over row-major."""
    lines = ["| filter | set | lines tiled / row | L1D misses tiled / row | instructions tiled / row | "
             "lookups/s tiled / row | per CPU second |", "|---|---|---:|---:|---:|---:|---:|"]
    for f in FILTERS:
        for s in SETS:
            row, tiled = misses.get((f, s, "row")), misses.get((f, s, "tiled"))
            if not row or not tiled:
                continue
            r, t = rates.get((f, s, "row"), (None, None)), rates.get((f, s, "tiled"), (None, None))
            ratio = lambda key: tiled[key] / row[key] if row[key] else None  # noqa: E731
            speed = lambda i: t[i] / r[i] if r[i] and t[i] else None  # noqa: E731
            lines.append(f"| {f} | {s} | {fmt(ratio('lines_per_lookup'), '.2f')} | "
                         f"{fmt(ratio('d1_read_misses_per_lookup'), '.2f')} | "
                         f"{fmt(ratio('instructions_per_lookup'), '.2f')} | {fmt(speed(0), '.2f')} | "
                         f"{fmt(speed(1), '.2f')} |")
    return lines


def plot(misses, out_png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), dpi=100)
    panels = [("d1_read_misses_per_lookup", "simulated L1D read misses per lookup"),
              ("ll_read_misses_per_lookup", "simulated last-level read misses per lookup")]
    for ax, (key, ylabel) in zip(axes, panels):
        for i, f in enumerate(FILTERS):
            for layout, style in (("row", "-"), ("tiled", "--")):
                pts = sorted((int(s[5:]), m[key]) for (ff, s, lay), m in misses.items()
                             if ff == f and lay == layout and s.startswith("ratio"))
                if pts:
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], style, marker="o", color=f"C{i}",
                            label=f"{f} ({layout})")
        ax.set_xscale("log", base=2)
        ax.set_xticks([1, 4, 16], ["1", "4", "16"])
        if key.startswith("ll"):  # log above 0.1, linear down to 0: trilinear's LL misses at 16 are 0
            ax.set_yscale("symlog", linthresh=0.1)
            ax.set_ylim(bottom=0)
        else:
            ax.set_yscale("log")
        ax.set_xlabel("anisotropy (major / minor; minor axis 2 texels)")
        ax.set_ylabel(ylabel)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=7, ncol=2)
    fig.suptitle("Cache misses against anisotropy (1024² noise, random uv and orientation, warm pass)")
    out_png.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(out_png, metadata={"Software": None})
    plt.close(fig)
    return out_png


def cache_section(docs_dir):
    """Markdown lines for docs/benchmarks.md, [] when nothing was measured."""
    misses = miss_rows()
    if not misses:
        return []
    rates, load = bench_rows()
    n = int(next(iter(misses.values()))["lookups_simulated"])
    md = [HEADING, "",
          f"From `bench/results/cache/` (`bench/cache_measure.sh`; method and reading in [cache.md](cache.md)). Per lookup "
          f"of a fixed workload ({n} footprints of each set): reads and lines are texel or table-node reads and "
          "distinct 64-byte lines, counted; misses are valgrind's simulation of this machine's L1D (32 KiB, "
          "8-way) and last-level cache (L3, 32 MiB, 16-way) in the measured pass, after the caches were "
          "emptied and warmed by a pass over the preceding footprints; the cold column is that warm-up pass "
          "(compulsory misses included). The simulator has no prefetcher: streaming the footprints themselves "
          "costs about 0.75 L1D misses per lookup in every row. instructions: simulated, per lookup. lookups/s: "
          "filters_bench, one thread, median of 5 interleaved repetitions"
          + (f", load average {' '.join(f'{x:.1f}' for x in load)} on 2 cores when it started." if load else "."),
          "", "Sets: plane and shuffled as in the micro-benchmarks (footprints 8192.. of the receding plane, in "
          "scan and in random order); ratioK: random uv and orientation, minor axis 2 texels, major 2K texels.",
          ""]
    md += table(rates, misses)
    md += ["", "The tiled layout (texture/core/texel_layout.h) against row-major, same rows. The counted and "
           "simulated columns are exact for this build; the speed ratios come from one short run and scatter by "
           "about ±15 % on a loaded machine (docs/cache.md has an interleaved, repeated comparison).", ""]
    md += tiled_table(rates, misses)
    if any(s.startswith("ratio") for (_, s, _) in misses):
        png = plot(misses, docs_dir / "img" / "bench" / "cache-misses-anisotropy.png")
        md += ["", "Misses against anisotropy on the ratio sets (solid row-major, dashed tiled; the left axis "
               "includes the 0.75 L1D misses per lookup of the footprint stream):", "",
               f"![misses against anisotropy]({png.relative_to(docs_dir)})"]
    return md


def splice(doc, section):
    """doc's text with its cache section (from HEADING to the next '## ' heading or the end) replaced."""
    lines = doc.rstrip("\n").split("\n")
    start = lines.index(HEADING) if HEADING in lines else len(lines)
    end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith("## ")), len(lines))
    return "\n".join(lines[:start] + section + lines[end:]) + "\n"


if __name__ == "__main__":
    docs = ROOT / "docs"
    section = cache_section(docs)
    print("\n".join(section))
    if "--splice" in sys.argv[1:]:
        path = docs / "benchmarks.md"
        path.write_text(splice(path.read_text(), section))
