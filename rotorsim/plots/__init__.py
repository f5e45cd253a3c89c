"""Matplotlib figures, one module per kind of plot.  Nothing here computes physics."""
