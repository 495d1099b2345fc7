"""Progress bars and verbosity for long work (sweeps, modal basis, influence map, rotor sweeps).

One switch for the whole process: :func:`configure` (the command line calls it from ``-v``/``-q``)
sets the logging level of the ``tpjb`` loggers and whether bars are drawn. Bars are drawn with
`tqdm` on standard error, and only when standard error is a terminal: logs, pipeline jobs and CI
see plain log lines instead.
"""

from __future__ import annotations

import logging
import sys
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from typing import Any, TypeVar

T = TypeVar("T")

_STATE = {"bars": True}


def configure(verbosity: int = 0) -> None:
    """``verbosity``: −1 quiet (errors only, no bars), 0 warnings and bars, 1 info, 2 debug."""
    level = {-1: logging.ERROR, 0: logging.WARNING, 1: logging.INFO}.get(verbosity, logging.DEBUG)
    logger = logging.getLogger("tpjb")
    logger.setLevel(level)
    if not any(getattr(h, "_tpjb", False) for h in logger.handlers):
        handler = logging.StreamHandler(sys.stderr)
        handler.setFormatter(logging.Formatter("tpjb: %(message)s"))
        handler._tpjb = True  # type: ignore[attr-defined]
        logger.addHandler(handler)
    _STATE["bars"] = verbosity >= 0


def bars_enabled() -> bool:
    """Whether :func:`progress` draws a bar (not quiet and standard error is a terminal)."""
    return bool(_STATE["bars"]) and hasattr(sys.stderr, "isatty") and sys.stderr.isatty()


def progress(items: Iterable[T], *, total: int | None = None, desc: str = "") -> Iterator[T]:
    """``items``, with a progress bar on a terminal (see :func:`bars_enabled`)."""
    if not bars_enabled():
        yield from items
        return
    from tqdm import tqdm

    with tqdm(items, total=total, desc=desc, file=sys.stderr, leave=False, dynamic_ncols=True) as bar:
        yield from bar


class _NoBar:
    """What :func:`bar` gives when no bar is drawn: ``update`` does nothing."""

    def update(self, n: int = 1) -> None:
        """Count ``n`` more items done (nothing to draw)."""

    def set_postfix_str(self, text: str) -> None:
        """Show ``text`` beside the bar (nothing to draw)."""


@contextmanager
def bar(total: int, *, desc: str = "", unit: str = "it") -> Iterator[Any]:
    """A progress bar to ``update(n)`` by hand (work that finishes in batches, e.g. a sweep's
    chains in parallel processes); a do-nothing object where :func:`bars_enabled` is false."""
    if not bars_enabled():
        yield _NoBar()
        return
    from tqdm import tqdm

    with tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=False, dynamic_ncols=True) as b:
        yield b
