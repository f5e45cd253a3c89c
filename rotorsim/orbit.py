"""Orbit geometry of a harmonic x-y motion (used by queries and plots alike)."""
import numpy as np


def orbit_axes(X: np.ndarray, Y: np.ndarray):
    """Major and minor semi-axes of the orbit x = Re(X e^{iwt}), y = Re(Y e^{iwt}).

    The orbit is the sum of a forward circle of radius |X + iY| / 2 and a backward one of
    radius |X - iY| / 2; the axes are their sum and difference.

    >>> import numpy as np
    >>> [float(a[0]) for a in orbit_axes(np.array([1.0]), np.array([1j]))]  # a circle
    [1.0, 1.0]
    """
    rf = np.abs(X + 1j * Y) / 2
    rb = np.abs(X - 1j * Y) / 2
    return rf + rb, np.abs(rf - rb)
