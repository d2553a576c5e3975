"""matplotlib set-up (Agg, no display), the palette, and saving figures atomically."""
import os
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from cycler import cycler  # noqa: E402

# Okabe-Ito palette (colour-blind safe).
OKABE_ITO = {
    "black": "#000000", "orange": "#E69F00", "skyblue": "#56B4E9", "green": "#009E73",
    "yellow": "#F0E442", "blue": "#0072B2", "vermillion": "#D55E00", "purple": "#CC79A7",
}
C_REWARD = OKABE_ITO["blue"]
C_PER_STEP = OKABE_ITO["purple"]
C_STEPS = OKABE_ITO["vermillion"]
C_TRAIN = OKABE_ITO["blue"]
C_TEST = OKABE_ITO["orange"]
C_DRIVE = OKABE_ITO["blue"]
C_DIED = OKABE_ITO["vermillion"]
C_BAND = OKABE_ITO["green"]
STATION_COLOURS = [OKABE_ITO[k] for k in
                   ("orange", "skyblue", "green", "purple", "vermillion", "blue", "yellow")]
SERIES_COLOURS = [OKABE_ITO[k] for k in
                  ("blue", "vermillion", "green", "orange", "skyblue", "purple", "black")]
DPI = 150

plt.rcParams.update({
    "figure.dpi": DPI, "savefig.dpi": DPI,
    "font.size": 9, "axes.titlesize": 9, "axes.labelsize": 9, "legend.fontsize": 7.5,
    "xtick.labelsize": 8, "ytick.labelsize": 8, "figure.titlesize": 11,
    "axes.prop_cycle": cycler(color=SERIES_COLOURS),
    "axes.spines.top": False, "axes.spines.right": False,
    "axes.grid": True, "grid.alpha": 0.3, "grid.linewidth": 0.6,
    "image.cmap": "viridis", "legend.frameon": False,
    "axes.formatter.useoffset": False,  # an offset ("+1e4") on an axis is easy to miss
    "svg.hashsalt": "mindgraph-report",  # stable ids: same input, same SVG
})


def save_fig(fig, out_dir, stem, formats):
    """Each format under a temporary name, then renamed; the figure is closed."""
    try:
        for fmt_name in formats:
            final = os.path.join(out_dir, f"{stem}.{fmt_name}")
            tmp = os.path.join(out_dir, f".{stem}.{fmt_name}.tmp{os.getpid()}")
            meta = {"svg": {"Date": None}, "pdf": {"CreationDate": None}}.get(fmt_name, {})
            try:
                fig.savefig(tmp, format=fmt_name, dpi=DPI, metadata=meta)
                os.replace(tmp, final)
            except BaseException:
                if os.path.exists(tmp):
                    os.remove(tmp)
                raise
    finally:
        plt.close(fig)


def wrap_title(fig, text, fontsize=12):
    """Each line of a figure title wrapped to the figure's width (a narrow figure would
    cut it at both edges)."""
    chars = max(20, int(fig.get_figwidth() * 72 / (0.6 * fontsize)))
    return "\n".join(textwrap.fill(line, chars) for line in text.split("\n"))


def no_data(ax, text):
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes,
            fontsize=9, color="0.35", wrap=True)
    ax.set_xticks([])
    ax.set_yticks([])
    ax.grid(False)
    for sp in ax.spines.values():
        sp.set_visible(False)


def count_unit(vmax):
    """(divisor, unit words) that keep colour-bar numbers short and say their scale in
    words rather than in a small exponent."""
    for div, words in ((1e9, "billions"), (1e6, "millions"), (1e3, "thousands")):
        if vmax >= div:
            return div, words
    return 1.0, ""
