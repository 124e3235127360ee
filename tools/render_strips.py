#!/usr/bin/env python3
"""Render the snapshot strip of every gait in a labelled-gaits file to PNG.

    tools/render_strips.py tests/data/labelled-gaits.json OUTDIR [--ubot build/tools/ubot] [--only g01,g07]

For each gait, `ubot classify --strip` writes the SVG (its printed class is
discarded: whoever labels from the strips must not see it) and rsvg-convert
(Debian's librsvg2-bin) turns it into OUTDIR/NAME.png. docs/patterns.md,
"Labelled gaits", says how the set was made.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("gaits", help="labelled-gaits JSON file")
    p.add_argument("out", help="directory for NAME.svg and NAME.png (created)")
    p.add_argument("--ubot", default=os.path.join(os.path.dirname(__file__), "..", "build", "tools", "ubot"))
    p.add_argument("--only", default="", help="comma-separated gait names (default: all)")
    a = p.parse_args()
    if shutil.which("rsvg-convert") is None:
        print("render_strips: rsvg-convert not found (apt install librsvg2-bin)", file=sys.stderr)
        return 2
    with open(a.gaits) as f:
        gaits = json.load(f)["gaits"]
    only = set(filter(None, a.only.split(",")))
    os.makedirs(a.out, exist_ok=True)
    for g in gaits:
        if only and g["name"] not in only:
            continue
        svg = os.path.join(a.out, g["name"] + ".svg")
        cmd = [a.ubot, "classify", "--robot", g["robot"], "--controller", g["controller"],
               "--genes", ",".join(repr(float(x)) for x in g["genes"]), "--strip", svg]
        r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if r.returncode != 0:
            print(f"render_strips: {g['name']}: {r.stderr.strip()}", file=sys.stderr)
            return 2
        subprocess.run(["rsvg-convert", svg, "-o", os.path.join(a.out, g["name"] + ".png")], check=True)
        print(os.path.join(a.out, g["name"] + ".png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
