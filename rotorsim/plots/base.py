"""Figure creation without a display (the Agg backend unless one is chosen)."""
from __future__ import annotations

import os


def new_figure(*args, **kwargs):
    os.environ.setdefault("MPLBACKEND", "Agg")
    import matplotlib.pyplot as plt
    return plt.subplots(*args, **kwargs)
