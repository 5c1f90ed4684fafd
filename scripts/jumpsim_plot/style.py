"""The look of every jumpsim figure: matplotlib's settings, figure sizes, line styles, titles.

One place for what the figures look like, so that the figure modules hold only what they draw.
"""

import matplotlib

from jumpsim_plotlib import plt

# Default resolution of every raster figure; pixel size = figsize * dpi.
DEFAULT_DPI = 100

# Run figure name -> size in inches (PNG pixel size = size * dpi, the tests rely on it).
RUN_FIGSIZES = {
    "fig4_stick": (10.0, 4.0),
    "fig5_rise": (6.4, 4.0),
    "fig6_velocity": (6.4, 4.0),
    "fig7_ground_reaction": (6.4, 4.0),
    "fig8_knee_angle": (6.4, 4.0),
    "fig9_torques": (6.4, 6.0),
    "fig10_energy": (6.4, 4.0),
    "joint_power": (6.4, 4.0),
    "energy_balance": (6.4, 4.0),
}
SWEEP_FIGSIZE = (6.4, 4.4)
FORWARD_SWEEP_FIGSIZE = (6.4, 6.4)  # the forward jump's Fig. 11: distance above, rise below
TITLE_FONTSIZE = 10
SWEEP_TITLE_FONTSIZE = 9

# The animation (GIF/MP4): size in inches and resolution.
GIF_SIZE_IN = (4.0, 4.8)
GIF_DPI = 80

# The stick figures (Fig. 4 and the animation): links, joints, head, centre of mass.
BODY_COLOR = "k"
COM_COLOR = "tab:red"
GROUND_COLOR = "0.3"

# The paper's vertical dashed lines at the phase boundaries, one colour per event kind, each kind
# named once in the figure's legend; a failed run's stop is dotted red, named by its event.
EVENT_LINE = dict(linestyle="--", linewidth=0.9, zorder=0)
EVENT_KINDS = {  # event of events.csv -> (legend text, colour)
    "thrust_start": ("thrust start", "0.35"),
    "takeoff": ("take-off", "tab:blue"),
    "touchdown": ("touchdown", "tab:green"),
    "liftoff": ("lift-off", "tab:purple"),
}
FAILURE_LINE = dict(color="tab:red", linestyle=":", linewidth=1.2, zorder=0)
EVENT_LEGEND_FONTSIZE = 7.5


def event_label(name):
    """The legend text of the lines at event `name` (a failure: 'stop: ' and its name)."""
    if name in EVENT_KINDS:
        return EVENT_KINDS[name][0]
    return "stop: " + name.replace("_", " ")

# Line styles of a sweep figure, one per line, and the paper's values drawn over them.
SWEEP_LINE_STYLES = ["o-", "s-", "^-", "v-", "D-", "x-", "+-", "<-", ">-"]
PAPER_MARKER = dict(marker="*", markersize=11, color="tab:red", linestyle="none", zorder=5)
PAPER_LINE = dict(color="tab:red", linestyle=":", linewidth=1.2)
# The rows of a sweep of forward jumps that ended `slip`, over its curves.
SLIP_MARKER = dict(marker="x", markersize=7, color="tab:red", linestyle="none", zorder=5)


def paper_style():
    """Plain black-on-white, MATLAB-like look of the paper's figures."""
    plt.rcParams.update({
        "font.size": 10,
        "axes.grid": True,
        "grid.color": "0.85",
        "grid.linewidth": 0.6,
        "axes.prop_cycle": matplotlib.cycler(color=["k", "tab:blue", "tab:red", "tab:green",
                                                    "tab:purple", "tab:orange", "tab:brown"]),
        "lines.linewidth": 1.3,
        "legend.fontsize": 9,
        "legend.framealpha": 0.9,
        "svg.fonttype": "none",
        "savefig.facecolor": "white",
    })


def new_run_figure(name):
    """An empty figure of the run figure `name`, at its size."""
    return plt.figure(figsize=RUN_FIGSIZES[name])


def run_title(fig, text, subtitle):
    """The figure's title: the figure's own text, then the run's parameters on a second line."""
    fig.suptitle(text + (f"\n{subtitle}" if subtitle else ""), fontsize=TITLE_FONTSIZE)
