"""Prints and writes the Table 1 markdown (seed 003) from run-table1's results.

Usage: table1_report.py OUTDIR FRAMES WARMUP SIZE SCENE...
Reads OUTDIR/SCENE-CONFIG-bench.json (volfuse bench --json; with more rounds, also
SCENE-CONFIG-bench-r2.json, -r3, ...: then times are medians over the rounds and each
ratio the median of the rounds' ratios) and
OUTDIR/SCENE-CONFIG-diff.txt (volfuse diff against the CPU reference, --threshold 4)
for the configurations of table1_configs.py; writes OUTDIR/table1.md. Used by
bench/run-table1 and scripts/device-bench.
"""
import json, os, re, statistics, sys

from table1_configs import CONFIGS

if len(sys.argv) < 6:
    sys.exit(__doc__)
out, frames, warmup, size, scenes = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:]
configs = list(CONFIGS)
heads = [head for head, _, _ in CONFIGS.values()]
def diff(name):
    t = open(f"{out}/{name}-diff.txt").read()
    psnr = re.search(r"psnr:\s+(\S+)", t).group(1)
    over = float(re.search(r"over 4/255:\s+(\S+)%", t).group(1))
    psnr_v = float("inf") if psnr in ("inf", "infinity") else float(psnr)
    return psnr_v, over
def rounds_of(s):
    n = 1
    while all(os.path.exists(f"{out}/{s}-{c}-bench-r{n + 1}.json") for c in configs):
        n += 1
    return n
rounds = min(rounds_of(s) for s in scenes)
lines = [f"Table 1 on our data: median wall ms per frame over {frames} frames ({warmup} warm-up) "
         f"x {rounds} round(s), "
         f"size {size}; resolve = median GPU ms of the stages the configurations change (classify "
         f"and resolve; the rest is the fill and the ray bounds, alike in all); fragments per frame, "
         f"and those a fixed array dropped (left out of its sort and blend); "
         f"correct = PSNR >= 40 dB and <= 2% of pixels over 4/255 against the CPU reference. The last "
         f"column: each fixed array's time over ppAO + ppDP's (> 1: ppAO + ppDP is faster).", ""]
lines.append("| scene | max depth | | " + " | ".join(heads) + " | 32, 64, 128 / ppAO+ppDP |")
lines.append("|---|---|---|" + "---|" * len(heads) + "---|")
def resolve_ms(bench):
    st = bench.get("stage_gpu_ms", {})
    return sum(st[k]["median"] for k in ("classify", "resolve") if k in st)
def ratios(runs):  # runs: per round, {config: time}; the median of the rounds' ratios
    return ", ".join(f"{statistics.median(t[f] / t['ppao-ppdp'] for t in runs):.2f}x"
                     for f in ("fixed32", "fixed64", "fixed128"))
for s in scenes:
    runs = [{c: json.load(open(f"{out}/{s}-{c}-bench{'' if r == 1 else f'-r{r}'}.json"))
             for c in configs} for r in range(1, rounds + 1)]
    b = runs[0]
    ms_runs = [{c: run[c]["wall_ms"]["median"] for c in configs} for run in runs]
    rs_runs = [{c: resolve_ms(run[c]) for c in configs} for run in runs]
    ms = {c: statistics.median(t[c] for t in ms_runs) for c in configs}
    rs = {c: statistics.median(t[c] for t in rs_runs) for c in configs}
    depth = max(b[c].get("max_depth_complexity", 0) for c in configs)
    ok = {}
    for c in configs:
        p, o = diff(f"{s}-{c}")
        ok[c] = ("yes" if p >= 40 and o <= 2 else "**no**") + f" ({p:.1f} dB, {o:.2f}%)"
    lines.append(f"| {s} | {depth} | ms | " + " | ".join(f"{ms[c]:.0f}" for c in configs) +
                 f" | {ratios(ms_runs)} |")
    lines.append("| | | resolve ms | " + " | ".join(f"{rs[c]:.0f}" for c in configs) +
                 f" | {ratios(rs_runs)} |")
    lines.append("| | | fragments | " +
                 " | ".join(f"{b[c]['fragments_per_frame']:.0f}" for c in configs) + " | |")
    lines.append("| | | dropped | " +
                 " | ".join(f"{b[c]['fragments_dropped_per_frame']:.0f}" for c in configs) +
                 " | |")
    lines.append("| | | correct | " + " | ".join(ok[c] for c in configs) + " | |")
text = "\n".join(lines) + "\n"
open(f"{out}/table1.md", "w").write(text)
print(text)
