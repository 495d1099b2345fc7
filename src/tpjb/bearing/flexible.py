"""Flexible pads in the bearing model: the pad's pseudo-modal basis as pad coordinates
(paper §2.3, eqs. 6–7; docs/pads.md).

The basis (:mod:`tpjb.pad.basis`) is computed on a pad meshed on the bearing's film mesh with at most
:data:`PAD_AXIAL_CAP` elements across the width (the bending modes do not change with the axial mesh,
docs/pads.md "Axially coarser pad mesh"), its film-face radial fields ``phi_r`` interpolated to the
film mesh's nodes; they become the film-thickness sensitivities
of the pad coordinates, and the modal masses and stiffnesses (full pad) join the structural
matrices. The tilt's modal stiffness, numerically ≈ 0 for the frictionless line pivot, is replaced by
the bearing file's pivot stiffness (0 by default), so that one mode per pad reproduces the rigid
model. Coordinate names follow docs/contracts.md: ``tilt``, then ``mode1``, ``mode2``… for bending.
"""

from __future__ import annotations

import numpy as np

from tpjb.bearing.model import PadCoordinates, film_mesh_for
from tpjb.cache import cached, pad_basis_inputs
from tpjb.config.bearing import Bearing
from tpjb.config.errors import ConfigError
from tpjb.pad.basis import PadBasis, build_pad_basis

#: axial elements of the pad mesh of the modal basis, per half width (a full pad: twice this): on the
#: paper bearing 8 instead of 16 changes the bending mode's modal stiffness by −0.003 %, its modal mass
#: by −0.006 % and its film-face shape by 9·10⁻⁵ of its maximum, for a third of the cost (docs/pads.md)
PAD_AXIAL_CAP = 8
_CACHE_SIZE = 16
_BASES: dict[tuple[Bearing, int], PadBasis] = {}   # keyed on the bearing's content (frozen)


def pad_basis_for(bearing: Bearing, n_modes: int) -> PadBasis:
    """The pseudo-modal basis of the bearing's pad on its film mesh: cached in memory, and in the
    user cache (:mod:`tpjb.cache`) where that is on (``tpjb solve`` without ``--no-cache``)."""
    if bearing.pads.type != "tilting":
        raise ConfigError("pads.type", bearing.pads.type, "flexible pads need tilting pads")
    key = (bearing, int(n_modes))
    if key not in _BASES:
        mesh = film_mesh_for(bearing)
        axial = pad_axial_elements(bearing)

        def build() -> PadBasis:
            coarse = None if axial == bearing.mesh.axial else film_mesh_for(bearing, axial=axial)
            return build_pad_basis(**basis_scalars(bearing), film_mesh=mesh, n_radial=bearing.mesh.radial,
                                   n_modes=n_modes, pad_film_mesh=coarse)

        def load(path) -> PadBasis:
            basis = PadBasis.from_npz(path)
            if not basis.matches(mesh) or basis.n_modes != int(n_modes):
                raise ValueError("basis of another film mesh or mode count")
            return basis

        basis = cached("pad-basis", {**pad_basis_inputs(bearing, n_modes), "pad_axial": axial}, build,
                       lambda b, path: b.to_npz(path), load, suffix=".npz")
        if len(_BASES) >= _CACHE_SIZE // 2:
            _BASES.pop(next(iter(_BASES)))
        _BASES[key] = basis
    return _BASES[key]


def pad_axial_elements(bearing: Bearing) -> int:
    """Axial elements of the film mesh the modal basis' pad is meshed on: the bearing's, at most
    :data:`PAD_AXIAL_CAP` per half width."""
    cap = PAD_AXIAL_CAP if bearing.mesh.half_symmetry else 2 * PAD_AXIAL_CAP
    return min(int(bearing.mesh.axial), cap)


_MODES: dict[tuple[Bearing, str, int], PadCoordinates] = {}


def pad_modes_from_basis(bearing: Bearing, basis: PadBasis, n_modes: int | None = None) -> PadCoordinates:
    """Pad coordinates of a (possibly truncated) modal basis, checked against the bearing's mesh.

    The same object is returned for the same bearing, basis content
    (:attr:`~tpjb.pad.basis.PadBasis.fingerprint`) and ``n_modes``, so that the discrete models
    built on it are cached too (the last 16).
    """
    n = basis.n_modes if n_modes is None else int(n_modes)
    key = (bearing, basis.fingerprint, n)
    hit = _MODES.get(key)
    if hit is not None:
        return hit
    modes = _pad_modes(bearing, basis, n)
    if len(_MODES) >= _CACHE_SIZE:
        _MODES.pop(next(iter(_MODES)))
    _MODES[key] = modes
    return modes


def _pad_modes(bearing: Bearing, basis: PadBasis, n: int) -> PadCoordinates:
    if not 1 <= n <= basis.n_modes:
        raise ConfigError("modes_per_pad", n, f"must lie in [1, {basis.n_modes}] for this modal basis")
    mesh = film_mesh_for(bearing)
    if not basis.matches(mesh):
        raise ConfigError("modal basis", "film mesh", "was computed on another film mesh than the "
                          "bearing's (rebuild it for this bearing file and mesh level)")
    differ = basis.differences(basis_scalars(bearing))
    if differ:
        raise ConfigError("modal basis", differ[0], "was computed for another pad (rebuild it for this "
                          "bearing file)")
    names = ("tilt",) + tuple(f"mode{k}" for k in range(1, n))
    stiffness = np.array(basis.modal_stiffness[:n], dtype=float)
    stiffness[0] = bearing.pads.pivot_stiffness
    return PadCoordinates(names=names, fields=np.array(basis.phi_r[:n], dtype=float), stiffness=stiffness,
                    mass=np.array(basis.modal_mass[:n], dtype=float))


def basis_scalars(bearing: Bearing) -> dict[str, float]:
    """The pad's geometry and material as :class:`~tpjb.pad.basis.PadBasis` records them [SI]."""
    mat = bearing.pad_material
    return {"radius": bearing.journal_radius, "pad_clearance": bearing.pad_clearance,
            "assembled_clearance": bearing.assembled_clearance, "arc": bearing.pads.arc,
            "offset": bearing.pads.offset, "thickness": bearing.pads.thickness, "width": bearing.pads.width,
            "youngs_modulus": mat.youngs_modulus, "poisson_ratio": mat.poisson_ratio, "density": mat.density}
