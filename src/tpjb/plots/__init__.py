"""Matplotlib figures (``matplotlib.figure.Figure``, no pyplot state): fields, paper, validation, rotor."""

from __future__ import annotations

import os
from typing import Any


def save_figure(fig: Any, path: str | os.PathLike[str], dpi: int = 150) -> None:
    """Write a figure atomically (:func:`tpjb.io.atomic.atomic_path`; the format from the file
    name), then close it (also when writing fails)."""
    from matplotlib import pyplot as plt

    from tpjb.io.atomic import atomic_path

    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=dpi)
    finally:
        plt.close(fig)
