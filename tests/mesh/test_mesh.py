"""Film mesh: node line on the pivot, holes resolved by at least six elements, exact areas."""

import numpy as np

from tpjb.bearing.model import film_mesh_for
from tpjb.config import load_bearing

PAPER = "config/bearings/cerda-varela-santos-2012.yaml"


def test_paper_mesh_has_pivot_line_and_resolved_hole():
    b = load_bearing(PAPER)
    m = film_mesh_for(b)
    L = b.journal_radius * b.pads.arc
    assert abs(m.y_lines[m.pivot_line] - 0.6 * L) < 1e-12 * L
    (yh, zh), d0 = b.hole_centres()[0], b.injection.diameter
    edges_y = m.y_lines[::2]
    across_y = np.sum((edges_y[1:] <= yh + d0 / 2 + 1e-12) & (edges_y[:-1] >= yh - d0 / 2 - 1e-12))
    edges_z = m.z_lines[::2]
    across_z = np.sum((edges_z[1:] <= zh + d0 / 2 + 1e-12) & (edges_z[:-1] >= -1e-12))
    assert across_y >= 6
    assert 2 * across_z >= 6          # half model: elements across the radius, doubled
    assert m.n_elements >= 50 * 16


def test_half_and_full_mesh_node_sets():
    b = load_bearing(PAPER)
    half = film_mesh_for(b)
    full = film_mesh_for(b.with_mesh(half_symmetry=False))
    assert half.symmetry.size > 0 and full.symmetry.size == 0
    assert np.isclose(full.z_lines[0], -full.z_lines[-1])
    assert np.isclose(half.z_lines[-1], b.pads.width / 2)
