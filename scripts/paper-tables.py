#!/usr/bin/env python3
"""Replaces the two `graspc paper` outputs quoted in docs/paper.md (the Sec. VI-A/B/C table
with its notes, and the Sec. VI-D round trip) with the real output of
`cargo run --release -- paper`, so the documentation never shows figures the program did
not print. Usage: scripts/paper-tables.py (from anywhere in the repository)."""

import pathlib
import subprocess
import sys

root = pathlib.Path(__file__).resolve().parent.parent
out = subprocess.run(
    ["cargo", "run", "--release", "--quiet", "--", "paper"],
    cwd=root, capture_output=True, text=True,
)
if out.returncode != 0:
    sys.exit(f"graspc paper failed ({out.returncode}):\n{out.stderr}")
lines = out.stdout.rstrip("\n").split("\n")


def block(first, last):
    """Lines of the output from the one starting with `first` to the one starting with
    `last` (inclusive)."""
    i = next(k for k, l in enumerate(lines) if l.startswith(first))
    j = next(k for k in range(i, len(lines)) if lines[k].startswith(last))
    return lines[i : j + 1]


planar = block("| experiment | quantity", "Note: k_q of (50)")
dlr = block("Sec. VI-D round trip on", "Sec. VI-D round trip:")

page = root / "docs" / "paper.md"
doc = page.read_text().split("\n")


def replace(text, new, first, last):
    i = next(k for k, l in enumerate(text) if l.startswith(first))
    j = next(k for k in range(i + 1, len(text)) if text[k].startswith(last))
    return text[:i] + new + text[j + 1 :]


doc = replace(doc, planar, "| experiment | quantity", "Note: k_q of (50)")
doc = replace(doc, dlr, "Sec. VI-D round trip on", "Sec. VI-D round trip:")
page.write_text("\n".join(doc))
print("docs/paper.md: the paper's tables replaced by the real output")
