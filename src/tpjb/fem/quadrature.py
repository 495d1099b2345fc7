"""Gauss–Legendre quadrature on [-1, 1]^d.

An n-point rule integrates polynomials of degree 2n − 1 exactly in each coordinate.
"""

from __future__ import annotations

from functools import cache

import numpy as np


@cache
def gauss_line(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Points (n,) and weights (n,) of the n-point Gauss–Legendre rule on [-1, 1]."""
    if n < 1:
        raise ValueError(f"number of Gauss points must be >= 1, got {n}")
    x, w = np.polynomial.legendre.leggauss(n)
    x.setflags(write=False)
    w.setflags(write=False)
    return x, w


@cache
def gauss_square(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Tensor rule on [-1, 1]²: points (n², 2) as (ξ, η), ξ fastest, and weights (n²,)."""
    x, w = gauss_line(n)
    xi, eta = np.meshgrid(x, x, indexing="xy")
    pts = np.column_stack([xi.ravel(), eta.ravel()])
    wts = np.outer(w, w).ravel()
    pts.setflags(write=False)
    wts.setflags(write=False)
    return pts, wts


@cache
def gauss_cube(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Tensor rule on [-1, 1]³: points (n³, 3) as (ξ, η, ζ), ξ fastest, and weights (n³,)."""
    x, w = gauss_line(n)
    zeta, eta, xi = np.meshgrid(x, x, x, indexing="ij")
    pts = np.column_stack([xi.ravel(), eta.ravel(), zeta.ravel()])
    wz, wy, wx = np.meshgrid(w, w, w, indexing="ij")
    wts = (wx * wy * wz).ravel()
    pts.setflags(write=False)
    wts.setflags(write=False)
    return pts, wts


def composite_square(n: int, sub: int) -> tuple[np.ndarray, np.ndarray]:
    """Composite rule: [-1, 1]² split into sub × sub cells, an n × n Gauss rule in each.

    Used where the integrand has a kink inside the element (the rim of an injection hole), where a
    single Gauss rule converges only slowly.
    """
    pts, wts = gauss_square(n)
    edges = np.linspace(-1.0, 1.0, sub + 1)
    centres = 0.5 * (edges[:-1] + edges[1:])
    half = 1.0 / sub
    cx, cy = np.meshgrid(centres, centres, indexing="xy")
    c = np.column_stack([cx.ravel(), cy.ravel()])
    all_pts = (c[:, None, :] + half * pts[None, :, :]).reshape(-1, 2)
    all_wts = np.tile(wts * half * half, len(c))
    return all_pts, all_wts
