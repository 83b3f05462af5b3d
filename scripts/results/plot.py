"""The chapter's figures (matplotlib, Agg: no display). Every axis is a
quantity in words with its unit (table.words); cases that did not end as
planned are drawn as their own markers, never joined into a curve.
ENABLED = False (results.py --no-figures) makes no file: the chapter's
text is the same either way."""
import os

ENABLED = True
SIZE_IN = (7.5, 5.0)
DPI = 120
FAILED_MARKERS = ["x", "s", "^", "D", "v"]  # one a way of not ending as planned
FAILED_COLOURS = ["red", "darkorange", "black", "purple", "brown"]
METADATA = {"Software": None}  # no version or date in the PNG: the same bytes each run


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams.update({"font.size": 10, "axes.grid": True, "grid.alpha": 0.3})
    return plt


def _finish(plt, fig, ax, png, entries):
    if len(ax.get_title()) > 70:  # a long title in a smaller font, not cut at the frame
        ax.title.set_fontsize(8.5)
    for axis, scale in ((ax.xaxis, ax.get_xscale()), (ax.yaxis, ax.get_yscale())):
        if scale == "linear":  # the values themselves on the ticks, no "+2.089e2" offset
            axis.get_major_formatter().set_useOffset(False)
    if entries > 8:
        ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5), ncol=1 + entries // 16)
    elif entries > 0:
        ax.legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(png), exist_ok=True)
    fig.savefig(png, dpi=DPI, metadata=METADATA)
    plt.close(fig)


def lines(png, title, xlabel, ylabel, series, failed=(), logx=False, logy=False):
    """series: [(label, [(x, y)])], one line each; failed: [(label, [(x, y)])],
    markers only (the cases that did not end as planned)."""
    if not ENABLED:
        return
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=SIZE_IN)
    entries = 0
    for label, pts in series:
        pts = [(x, y) for x, y in pts if x is not None and y is not None and (not logy or y > 0) and (not logx or x > 0)]
        if pts:
            ax.plot(*zip(*sorted(pts)), marker="o", markersize=4, label=label)
            entries += 1
    for (label, pts), marker, colour in zip(failed, FAILED_MARKERS * 3, FAILED_COLOURS * 3):
        pts = [(x, y) for x, y in pts if x is not None and y is not None and (not logy or y > 0)]
        if pts:
            ax.plot(*zip(*pts), linestyle="none", marker=marker, markersize=8, color=colour, label=label)
            entries += 1
    if entries == 0:
        ax.text(0.5, 0.5, "no case has a value", ha="center", transform=ax.transAxes)
    else:
        ax.set_xscale("log" if logx else "linear")
        ax.set_yscale("log" if logy else "linear")
    ax.set(title=title, xlabel=xlabel, ylabel=ylabel)
    _finish(plt, fig, ax, png, entries)


def work_precision(png, title, xlabel, curves):
    """curves: [(label, front [(x, err)], dominated [(x, err)])]: the Pareto
    front as a line, the dominated points as open markers of its colour."""
    if not ENABLED:
        return
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=SIZE_IN)
    for label, front, dominated in curves:
        if not front:
            continue
        line, = ax.plot(*zip(*sorted(front)), marker="o", markersize=4, label=label)
        if dominated:
            ax.plot(*zip(*dominated), linestyle="none", marker="o", markersize=7, markerfacecolor="none",
                    color=line.get_color())
    ax.set(xscale="log", yscale="log", title=title, xlabel=xlabel,
           ylabel="position error at the coast end [m]")
    ax.plot([], [], linestyle="none", marker="o", markerfacecolor="none", color="gray", label="dominated point")
    _finish(plt, fig, ax, png, len(curves) + 1)


def histogram(png, title, xlabel, values, marks):
    """Bars of the values; marks: [(label, x)] drawn as vertical lines."""
    if not ENABLED:
        return
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=SIZE_IN)
    ax.hist(values, bins=40, color="steelblue", edgecolor="white")
    for (label, x), style in zip(marks, ("-", "--", ":", "-.")):
        ax.axvline(x, color="black", linestyle=style, label=label)
    ax.set(title=title, xlabel=xlabel, ylabel="cases in the bin")
    _finish(plt, fig, ax, png, len(marks))


def convergence(png, title, ylabel, ns, values, lows, highs):
    """A statistic against the number of cases it is taken from, with its
    95 % bootstrap band."""
    if not ENABLED:
        return
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=SIZE_IN)
    ax.fill_between(ns, lows, highs, alpha=0.3, label="bootstrap 95 % interval")
    ax.plot(ns, values, marker="o", markersize=3, label="estimate from the first N cases")
    ax.set(xscale="log", title=title, xlabel="number of cases N", ylabel=ylabel)
    _finish(plt, fig, ax, png, 2)
