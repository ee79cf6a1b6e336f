#!/usr/bin/env python3
"""Regenerates the measured tables of Documentation/results.md from the benchmark outputs in
Testing/Benchmarks/results (the report of `animseg benchmark`, its run on the synthetic
animations, the rig and scale benchmarks).

Each generated block of the page sits between `<!-- BEGIN name -->` and `<!-- END name -->`;
the text around the blocks is kept. `--check` changes nothing and exits 1 when the page is not
up to date (a test runs it so)."""

import argparse
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
RESULTS = ROOT / "Testing" / "Benchmarks" / "results"
PAGE = ROOT / "Documentation" / "results.md"


def section(markdown, title):
    """The body of the section `## title` (up to the next section of the same level)."""
    match = re.search(r"^## " + re.escape(title) + r"\n(.*?)(?=^## |\Z)", markdown, re.M | re.S)
    if not match:
        raise SystemExit(f"update_results_page: no section '## {title}' in the report")
    body = match.group(1).strip()
    # Sub-sections become bold lines: the page has its own headings.
    return re.sub(r"^### (.*)$", r"**\1**", body, flags=re.M)


def blocks():
    report = (RESULTS / "report.md").read_text()
    synthetic = (RESULTS / "synthetic" / "report.md").read_text()
    rig = (RESULTS / "rig-benchmark.txt").read_text().strip()
    return {
        "quality": section(report, "Quality: scale-free E_RMS by method and segment count"),
        "default-stages": section(report, "Default method: stages at 18 segments"),
        "table1": section(report, "Per-stage times: the paper's Table 1 side by side"),
        "synthetic-quality": section(
            synthetic, "Quality: scale-free E_RMS by method and segment count"),
        "rig": "```\n" + rig + "\n```",
        "scale": (RESULTS / "scale-benchmark.md").read_text().strip(),
    }


def render(page, generated):
    for name, text in generated.items():
        pattern = re.compile(r"(<!-- BEGIN %s -->\n).*?(<!-- END %s -->)" % (name, name), re.S)
        if not pattern.search(page):
            raise SystemExit(f"update_results_page: {PAGE} has no block '{name}'")
        page = pattern.sub(lambda m: m.group(1) + text + "\n" + m.group(2), page)
    return page


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="exit 1 if the page differs from what would be generated")
    arguments = parser.parse_args()
    current = PAGE.read_text()
    updated = render(current, blocks())
    if arguments.check:
        if updated != current:
            print(f"{PAGE} is out of date: run {pathlib.Path(__file__).name}", file=sys.stderr)
            return 1
        return 0
    PAGE.write_text(updated)
    return 0


if __name__ == "__main__":
    sys.exit(main())
