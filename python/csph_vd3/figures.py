"""The figure of an example's observe script: one set of axes with its labels and legend,
saved into the example's out/ folder (ignored by git)."""
from pathlib import Path


def axes(figsize=(7, 4)):
    """a figure with one set of axes, on matplotlib's file backend"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt.subplots(figsize=figsize)


def save(fig, ax, xlabel, ylabel, title, png, folder=None):
    """label the axes, add the legend and write folder/out/png (folder: the working folder)"""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    out = Path(folder or Path.cwd()) / "out"
    out.mkdir(exist_ok=True)
    fig.tight_layout()
    fig.savefig(out / png, dpi=110)
    return out / png
