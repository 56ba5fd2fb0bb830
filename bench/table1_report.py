"""Prints and writes the Table 1 markdown (seed 003) from run-table1's results.

Usage: table1_report.py OUTDIR FRAMES WARMUP SIZE SCENE...
Reads OUTDIR/SCENE-CONFIG-bench.json (volfuse bench --json) and
OUTDIR/SCENE-CONFIG-diff.txt (volfuse diff against the CPU reference, --threshold 4)
for the configurations of table1_configs.py; writes OUTDIR/table1.md. Used by
bench/run-table1 and scripts/device-bench.
"""
import json, re, sys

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
lines = [f"Table 1 on our data: median wall ms per frame over {frames} frames ({warmup} warm-up), "
         f"size {size}; resolve = median GPU ms of the stages the configurations change (classify "
         f"and resolve; the rest is the fill and the ray bounds, alike in all); fragments per frame; "
         f"correct = PSNR >= 40 dB and <= 2% of pixels over 4/255 against the CPU reference. The last "
         f"column: each fixed array's time over ppAO + ppDP's (> 1: ppAO + ppDP is faster).", ""]
lines.append("| scene | max depth | | " + " | ".join(heads) + " | 32, 64, 128 / ppAO+ppDP |")
lines.append("|---|---|---|" + "---|" * len(heads) + "---|")
def resolve_ms(bench):
    st = bench.get("stage_gpu_ms", {})
    return sum(st[k]["median"] for k in ("classify", "resolve") if k in st)
def ratios(t):
    return ", ".join(f"{t[f] / t['ppao-ppdp']:.2f}x" for f in ("fixed32", "fixed64", "fixed128"))
for s in scenes:
    b = {c: json.load(open(f"{out}/{s}-{c}-bench.json")) for c in configs}
    ms = {c: b[c]["wall_ms"]["median"] for c in configs}
    rs = {c: resolve_ms(b[c]) for c in configs}
    depth = max(b[c].get("max_depth_complexity", 0) for c in configs)
    ok = {}
    for c in configs:
        p, o = diff(f"{s}-{c}")
        ok[c] = ("yes" if p >= 40 and o <= 2 else "**no**") + f" ({p:.1f} dB, {o:.2f}%)"
    lines.append(f"| {s} | {depth} | ms | " + " | ".join(f"{ms[c]:.0f}" for c in configs) +
                 f" | {ratios(ms)} |")
    lines.append("| | | resolve ms | " + " | ".join(f"{rs[c]:.0f}" for c in configs) +
                 f" | {ratios(rs)} |")
    lines.append("| | | fragments | " +
                 " | ".join(f"{b[c]['fragments_per_frame']:.0f}" for c in configs) + " | |")
    lines.append("| | | correct | " + " | ".join(ok[c] for c in configs) + " | |")
text = "\n".join(lines) + "\n"
open(f"{out}/table1.md", "w").write(text)
print(text)
