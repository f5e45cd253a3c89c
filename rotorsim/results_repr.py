"""How results show themselves: a short ``repr``, and in Jupyter their plot and summary.

``print(result)`` in an interactive session should fit on a line or two; the numbers are
in ``to_dict()``, ``csv_table()`` and ``summary()``.  In a notebook a result displays its
``summary()`` and its ``plot()`` (:class:`NotebookDisplay`: ``_repr_html_``, ``_repr_png_``
and, so that one display renders the figure once, ``_repr_mimebundle_``).

Every result class gets the notebook methods in one of two ways, both the same methods:
it derives from :class:`NotebookDisplay`, or it uses :data:`short_repr` as its ``__repr__``
(which adds them to the class it is assigned in, where the class does not define them).
"""
from __future__ import annotations

import base64
import dataclasses
import html
import types

import numpy as np


def _brief(value) -> str:
    if isinstance(value, np.ndarray):
        return f"<{value.dtype} array {'x'.join(map(str, value.shape)) or 'scalar'}>"
    if isinstance(value, (list, tuple)) and len(value) > 4:
        return f"<{type(value).__name__} of {len(value)}>"
    if isinstance(value, dict):
        return f"<dict of {len(value)}>"
    if isinstance(value, (str, int, float, bool, type(None), np.generic)):
        return repr(value)
    if isinstance(value, (list, tuple)):
        return f"[{', '.join(_brief(v) for v in value)}]"
    return f"<{type(value).__name__}>"


def _short_repr(result) -> str:
    parts = [f"{f.name}={_brief(getattr(result, f.name))}" for f in dataclasses.fields(result)
             if f.repr]
    return f"{type(result).__name__}({', '.join(parts)})"


class NotebookDisplay:
    """Jupyter display of a result: its ``summary()`` (else its ``repr``) and its ``plot()``.

    ``_repr_png_`` is the plot as PNG bytes (None for a result without one), ``_repr_html_``
    the summary as preformatted text with the plot under it.  Jupyter asks for
    ``_repr_mimebundle_`` first, which gives both from one rendering of the figure.
    """

    def _summary_text(self) -> str:
        summary = getattr(self, "summary", None)
        return summary() if callable(summary) else repr(self)

    #: for a class without ``plot()``: ``"module:function"`` of a query whose result plots it
    #: (the plant: its drawing), named as text so that the class's layer does not import it
    _display_figure: str | None = None

    def _figure(self):
        if callable(getattr(self, "plot", None)):
            return self.plot()
        if self._display_figure:
            import importlib
            module, _, attr = self._display_figure.partition(":")
            return getattr(importlib.import_module(module), attr)(self).plot()
        return None

    def _repr_png_(self) -> bytes | None:
        import io

        import matplotlib.pyplot as plt
        fig = self._figure()
        if fig is None:
            return None
        try:     # rotorsim's figures show their texts literally when drawn (plots.base.new_figure)
            buf = io.BytesIO()
            fig.savefig(buf, format="png", dpi=100, bbox_inches="tight")
            return buf.getvalue()
        finally:
            plt.close(fig)

    def _repr_html_(self, png: bytes | None = None) -> str:
        from .errors import UNSHOWABLE
        # control characters of a rig's name escaped, as the command line prints them
        text = html.escape(UNSHOWABLE.sub(lambda m: ascii(m.group())[1:-1], self._summary_text()))
        out = f'<div class="rotorsim-result"><pre>{text}</pre>'
        png = self._repr_png_() if png is None else png
        if png:
            out += (f'<img alt="{html.escape(type(self).__name__)} plot" '
                    f'src="data:image/png;base64,{base64.b64encode(png).decode("ascii")}"/>')
        return out + "</div>"

    def _repr_mimebundle_(self, include=None, exclude=None) -> dict:
        png = self._repr_png_()
        bundle = {"text/plain": repr(self), "text/html": self._repr_html_(png=png or b"")}
        if png:
            bundle["image/png"] = png
        return bundle


_NOTEBOOK_METHODS = ("_summary_text", "_display_figure", "_figure", "_repr_png_", "_repr_html_", "_repr_mimebundle_")


class ShortRepr:
    """The short ``repr`` of a dataclass result: ``ClassName(field=value, ...)`` with arrays and
    long lists as their sizes.  Assigned as a class's ``__repr__`` it also gives that class the
    :class:`NotebookDisplay` methods it does not define itself.

    Examples
    --------
    >>> from dataclasses import dataclass
    >>> @dataclass
    ... class R:
    ...     speed_rpm: np.ndarray
    ...     rig_name: str = ""
    ...     __repr__ = short_repr
    >>> R(np.zeros(601), "rig")
    R(speed_rpm=<float64 array 601>, rig_name='rig')
    >>> "<pre>" in R(np.zeros(3))._repr_html_()
    True
    """

    def __call__(self, result) -> str:
        return _short_repr(result)

    def __get__(self, obj, owner=None):
        return self if obj is None else types.MethodType(self, obj)

    def __set_name__(self, owner, name) -> None:
        for method in _NOTEBOOK_METHODS:
            if not hasattr(owner, method):
                setattr(owner, method, NotebookDisplay.__dict__[method])


short_repr = ShortRepr()
