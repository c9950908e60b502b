"""What every figure of tools/plot_*.py shares: the title from the case, the colour maps, saving.

A case's optional `title` key names its figures (from the run's summary.json; a sweep: from its
first run's, else from its case file); without it, the run folder's name does (a sweep: the
folder of its case file). Colour maps are perceptually
uniform (viridis for a field, cividis for a second one), so that a value reads the same
everywhere on the scale and in greyscale print.
"""
import json
import os
import sys
import tomllib

import matplotlib

# Text stays text in vector output (editable in Inkscape or Illustrator, searchable in a PDF).
matplotlib.rcParams["svg.fonttype"] = "none"
matplotlib.rcParams["pdf.fonttype"] = 42

FIELD_MAP = "viridis"
SECOND_MAP = "cividis"
FORMATS = (".png", ".pdf", ".svg")


def read_summary(run_dir):
    """RUN_DIR/summary.json as a dict, or {} when there is none or it cannot be read."""
    try:
        with open(os.path.join(run_dir, "summary.json")) as f:
            summary = json.load(f)
        return summary if isinstance(summary, dict) else {}
    except (OSError, ValueError):
        return {}


def case_title(summary, fallback_dir):
    """The case's `title` from a summary.json, else the name of the folder fallback_dir."""
    case = summary.get("case", {}) if isinstance(summary, dict) else {}
    title = case.get("title") if isinstance(case, dict) else None
    if isinstance(title, str) and title.strip():
        return title.strip()
    return os.path.basename(os.path.normpath(os.path.abspath(fallback_dir)))


def case_file_title(path):
    """The `title` of a case file, or None (no file, no title, not TOML)."""
    try:
        with open(path, "rb") as f:
            title = tomllib.load(f).get("title")
        return title.strip() if isinstance(title, str) and title.strip() else None
    except (OSError, ValueError):
        return None


def check_out(tool, out):
    """Exits with a message when --out does not end in a format matplotlib is asked to write."""
    if os.path.splitext(out)[1].lower() not in FORMATS:
        sys.exit(f"{tool}: error: --out {out}: the file must end in {', '.join(FORMATS)}")


def save(fig, out):
    """Writes the figure (PNG at 150 dpi; PDF and SVG as vectors) and prints its path."""
    fig.savefig(out, dpi=150)
    print(out)
