"""Figure creation without a display (the Agg backend unless one is chosen), and
texts shown as written."""
from __future__ import annotations

import os

from ..errors import UNSHOWABLE


def new_figure(*args, **kwargs):
    """``plt.subplots`` with a figure whose texts (titles with the rig's name, legends
    with its sensors' names) are shown literally whenever it is laid out or drawn."""
    os.environ.setdefault("MPLBACKEND", "Agg")
    import matplotlib.pyplot as plt
    kwargs.setdefault("FigureClass", _literal_figure_class())
    return plt.subplots(*args, **kwargs)


_LITERAL_FIGURE = None


def _literal_figure_class():
    """A Figure that calls :func:`plain_texts` before laying out or drawing itself
    (made on first use: importing matplotlib costs 0.3 s)."""
    global _LITERAL_FIGURE
    if _LITERAL_FIGURE is None:
        from matplotlib.figure import Figure

        class LiteralTextFigure(Figure):
            def tight_layout(self, *args, **kwargs):
                plain_texts(self)
                return super().tight_layout(*args, **kwargs)

            def draw(self, renderer):
                plain_texts(self)
                return super().draw(renderer)

        _LITERAL_FIGURE = LiteralTextFigure
    return _LITERAL_FIGURE


def showable(text: str) -> str:
    """``text`` with control characters and lone surrogates written as escapes."""
    return UNSHOWABLE.sub(lambda m: ascii(m.group())[1:-1], text)


def plain_texts(fig) -> None:
    """Show the texts of ``fig`` literally: no mathtext, no control characters.

    A rig named ``a $x$ rig`` is a name, not a formula: mathtext would render it as
    one, and an unbalanced ``$`` made every plot fail.  No plot of rotorsim writes
    mathtext on purpose; the tick labels (``10^{-5}`` on log axes), which matplotlib
    writes in mathtext itself, are left alone.
    """
    from matplotlib.text import Text
    ticks = set()
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                ticks.update(map(id, (tick.label1, tick.label2)))
    for text in fig.findobj(Text):
        if id(text) in ticks:
            continue
        text.set_parse_math(False)
        raw = text.get_text()
        clean = shortened(showable(raw))
        if clean != raw:
            text.set_text(clean)


#: the longest line of a plot text (a title with the rig's name fits about 90 characters);
#: a 100 kB rig name took 32 s to lay out and made a figure metres wide
MAX_LINE_CHARS = 90
MAX_TEXT_LINES = 6
_TAIL = 34      # kept after the cut: the end of a title says what the plot is


def shortened(text: str) -> str:
    """``text`` with each line cut in its middle to :data:`MAX_LINE_CHARS` (the start, where
    a title has the rig's name, and the end, which says what the plot shows, are kept) and
    at most :data:`MAX_TEXT_LINES` lines; each cut is marked with "...".

    Examples
    --------
    >>> t = shortened("N" * 1000 + ": imbalance response")
    >>> len(t), t.endswith("NNN: imbalance response"), "..." in t
    (90, True, True)
    """
    lines = text.split("\n")
    out = [line if len(line) <= MAX_LINE_CHARS
           else line[:MAX_LINE_CHARS - _TAIL - 3] + "..." + line[-_TAIL:] for line in lines]
    if len(out) > MAX_TEXT_LINES:
        out = out[:MAX_TEXT_LINES - 1] + ["..."]
    return "\n".join(out)
