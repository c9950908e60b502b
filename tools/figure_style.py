"""What every figure of tools/plot_*.py shares: the title from the case, the colour maps, saving.

A case's optional `title` key names its figures; without it, the run folder's name does (a
sweep: the folder of its case file). Colour maps are perceptually
uniform (viridis for a field, cividis for a second one), so that a value reads the same
everywhere on the scale and in greyscale print.
"""
import json
import os
import sys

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


def check_out(tool, out):
    """Exits with a message when --out does not end in a format matplotlib is asked to write."""
    if os.path.splitext(out)[1].lower() not in FORMATS:
        sys.exit(f"{tool}: error: --out {out}: the file must end in {', '.join(FORMATS)}")


def save(fig, out):
    """Writes the figure (PNG at 200 dpi; PDF and SVG as vectors) and prints its path."""
    fig.savefig(out, dpi=200)
    print(out)
