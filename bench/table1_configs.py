"""Writes the paper's Table 1 configurations (seed 003) of one scene as scene copies.

Usage: table1_configs.py SCENE OUTDIR NAME    (or --names: print the configuration names)
Writes OUTDIR/NAME-CONFIG.json for each configuration below, with every file path
made absolute (the copies live elsewhere than the scene) and the renderer set to
"abuffer". Used by bench/run-table1 and scripts/device-bench.
"""
import json
import os
import sys

# name: (column head, render.abuffer.arrays, render.abuffer.paging), in the table's order
CONFIGS = {
    "fixed32": ("32", [32], False),
    "fixed64": ("64", [64], False),
    "fixed128": ("128", [128], False),
    "ppao": ("128–8 (ppAO)", [8, 16, 32, 64, 128], False),
    "dp8": ("8* (ppDP)", [8], True),
    "dp16": ("16* (ppDP)", [16], True),
    "ppao-ppdp": ("ppAO + ppDP", [8, 16, 32, 64], True),
}


def main(src, out, name):
    base = os.path.dirname(os.path.abspath(src))

    def absolute(p):
        return p if os.path.isabs(p) else os.path.normpath(os.path.join(base, p))

    scene = json.load(open(src))
    for v in scene.get("volumes", []):
        if v["file"] == "procedural":
            if "molecule" in v["procedural"]:
                v["procedural"]["molecule"] = absolute(v["procedural"]["molecule"])
        else:
            v["file"] = absolute(v["file"])
    for key in ("meshes", "lines", "molecules"):
        for m in scene.get(key, []):
            if "file" in m:
                m["file"] = absolute(m["file"])
    for c, (_, arrays, paging) in CONFIGS.items():
        scene.setdefault("render", {})["renderer"] = "abuffer"
        scene["render"]["abuffer"] = {"arrays": arrays, "paging": paging}
        with open(f"{out}/{name}-{c}.json", "w") as f:
            json.dump(scene, f, indent=1)


if __name__ == "__main__":
    if sys.argv[1:] == ["--names"]:
        print(" ".join(CONFIGS))
    elif len(sys.argv) == 4:
        main(*sys.argv[1:])
    else:
        sys.exit(__doc__)
