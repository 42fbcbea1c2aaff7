"""Matplotlib for the figures, without a display."""

from __future__ import annotations


def setup_matplotlib():
    """pyplot with the Agg backend and the figures' common style."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({"font.size": 8, "axes.grid": True, "grid.alpha": 0.3, "legend.fontsize": 7})
    return plt
