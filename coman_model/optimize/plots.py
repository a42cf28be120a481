"""Figures of an optimisation folder."""
from __future__ import annotations


def plot_fitness(history_csv, png, title=""):
    """The report's figure 5.2: best fitness of each iteration (worst of the K runs),
    the best so far, the swarm mean, stage boundaries at 100, 200, 300."""
    import matplotlib.pyplot as plt
    from .run import read_history
    h = read_history(history_csv)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    it = h["iteration"] + 1
    ax.plot(it, h["best_fitness"], "k.-", lw=1, label="best of the iteration")
    ax.plot(it, h["best_so_far"], color="tab:green", lw=1.5, label="best so far")
    ax.plot(it, h["mean_fitness"], color="tab:gray", lw=0.8, ls=":", label="population mean")
    for k, y in enumerate((100, 200, 300)):
        ax.axhline(y, color="tab:red", lw=0.6, ls="--")
        ax.text(0.99, y + 3, f"stage {k + 2}", transform=ax.get_yaxis_transform(),
                ha="right", va="bottom", fontsize=7, color="tab:red")
    ax.set_ylim(0, 400)
    ax.set_xlabel("iteration")
    ax.set_ylabel("fitness (worst of the runs)")
    ax.set_title(title or "fitness progression (report fig. 5.2)", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)
    return png
