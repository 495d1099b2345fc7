"""The pad's pseudo-modal basis as the bearing solver consumes it, with NetCDF caching
(paper eq. 6–7, §2.3; docs/pads.md).

:func:`build_pad_basis` meshes the pad on the film mesh's node lines, assembles K_s and M_s, solves the
constrained eigenproblem and returns a frozen :class:`PadBasis`. Everything in it refers to the
**full pad** (a half model's modal masses and stiffnesses are multiplied by 2), except ``phi_r``, which
is a nodal field on the film mesh as given (half or full).

How the bearing uses it (docs/pads.md), per pad with modal coordinates q (q[0] = tilt δ in
rad, positive CCW; q[k ≥ 1] bending amplitudes in m):

- film thickness      h += Σ_k q_k phi_r[k]       (phi_r outward from the journal positive)
- modal force         Q_k = area_factor · ∫_film p phi_r[k] dA   (area_factor = 2 for a half film mesh)
- modal equation      modal_mass[k] q̈_k + modal_stiffness[k] q_k = Q_k   (full-pad values; the
  tilt's stiffness is ≈ 0: a frictionless pivot)
"""

from __future__ import annotations

import logging
import time
from collections.abc import Mapping
from dataclasses import dataclass, fields
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

import tpjb
from tpjb.digest import content_digest
from tpjb.fem import hex20
from tpjb.mesh.film import FilmMesh
from tpjb.mesh.pad import PadMesh, build_pad_mesh
from tpjb.pad.elasticity import elasticity_matrices
from tpjb.pad.modes import DEFAULT_SHIFT, pseudo_modal_basis, representative_pressure

if TYPE_CHECKING:
    import xarray as xr

log = logging.getLogger(__name__)

_SCALARS = {  # name: (units, long_name)
    "radius": ("m", "journal radius R"),
    "pad_clearance": ("m", "machined pad clearance C_p = R_s - R"),
    "assembled_clearance": ("m", "assembled clearance C_b"),
    "arc": ("rad", "pad arc alpha0"),
    "offset": ("1", "pivot offset as a fraction of the arc from the leading edge"),
    "thickness": ("m", "pad thickness"),
    "width": ("m", "pad width L (full)"),
    "youngs_modulus": ("Pa", "pad Young's modulus"),
    "poisson_ratio": ("1", "pad Poisson ratio"),
    "density": ("kg m-3", "pad density"),
    "r_pivot": ("m", "pivot-line distance from the bearing centre R_piv = R + C_b + thickness"),
    "pad_mass": ("kg", "mass of the full pad"),
    "tilt_eigenvalue": ("rad2 s-2", "first eigenvalue omega^2 of the constrained model (ideally 0)"),
    "tilt_shape_error": ("1", "M-norm deviation of the first eigenvector from the rigid tilt"),
}


@dataclass(frozen=True)
class PadBasis:
    """Pseudo-modal basis of one pad (identical for all pads of a bearing), full-pad values.

    Attributes
    ----------
    radius, pad_clearance, assembled_clearance, thickness, width : R, C_p, C_b, Δs, L [m] (L full).
    arc : α0 [rad]. offset : γ [-]. youngs_modulus [Pa], poisson_ratio [-], density [kg/m³].
    n_radial : elements through the thickness. half : the film mesh (and FE model) is a half model.
    y_lines, z_lines : node lines of the film mesh [m] (incl. midside lines), as ``FilmMesh``.
    mode_names : ("tilt", "bending1", …[, "static1"]).
    frequencies_hz : (n_modes,) natural frequencies of the constrained pad [Hz] (tilt ≈ 0).
    modal_mass : (n_modes,) **full-pad** modal masses: [kg m²/rad²] for the tilt (the moment of
        inertia about the pivot line), [kg] for bending modes (unit max |radial| normalisation).
    modal_stiffness : (n_modes,) **full-pad** modal stiffnesses [N m/rad², N/m] (tilt ≈ 0).
    phi_r : (n_modes, n_film_nodes) outward radial film-face displacement per unit modal
        coordinate [m/rad for the tilt ≈ −R_piv sin φ; m/m for bending], film-node order.
    r_pivot : R_piv [m]. pad_mass : full pad [kg].
    tilt_eigenvalue [rad²/s²], tilt_shape_error [-]: checks of the first eigenpair (for a rigid
        basis, n_modes = 1, no eigensolve is done: the Rayleigh quotient of the tilt and NaN).
    angles : film-face node placement of the pad mesh ("pad" or "bearing").
    pivot_width : width of the pivot contact strip [m] (0: line pivot).
    pad_axial_lines : node lines across the width of the pad mesh the basis was computed on (0:
        the film mesh's own, ``len(z_lines)``); fewer where the pad was meshed on an axially
        coarser film mesh and ``phi_r`` interpolated to the film mesh (:func:`build_pad_basis`).
    """

    radius: float
    pad_clearance: float
    assembled_clearance: float
    arc: float
    offset: float
    thickness: float
    width: float
    youngs_modulus: float
    poisson_ratio: float
    density: float
    n_radial: int
    half: bool
    y_lines: np.ndarray
    z_lines: np.ndarray
    mode_names: tuple
    frequencies_hz: np.ndarray
    modal_mass: np.ndarray
    modal_stiffness: np.ndarray
    phi_r: np.ndarray
    r_pivot: float
    pad_mass: float
    tilt_eigenvalue: float
    tilt_shape_error: float
    angles: str = "pad"
    pivot_width: float = 0.0
    pad_axial_lines: int = 0

    @property
    def n_modes(self) -> int:
        return len(self.mode_names)

    @property
    def pivot_inertia(self) -> float:
        """Moment of inertia of the full pad about the pivot line [kg m²] (= modal_mass[0])."""
        return float(self.modal_mass[0])

    def matches(self, film_mesh: FilmMesh, rtol: float = 1e-12) -> bool:
        """True if ``film_mesh`` has this basis' node lines (so ``phi_r`` is in its node order)."""
        return (bool(film_mesh.half) == self.half
                and film_mesh.y_lines.shape == self.y_lines.shape
                and film_mesh.z_lines.shape == self.z_lines.shape
                and np.allclose(film_mesh.y_lines, self.y_lines, rtol=rtol, atol=0)
                and np.allclose(film_mesh.z_lines, self.z_lines, rtol=rtol, atol=0))

    def differences(self, expected: Mapping[str, float], rtol: float = 1e-12) -> list[str]:
        """The scalars of this basis (names of :data:`_SCALARS`, e.g. ``pad_clearance``) that differ
        from ``expected`` by more than ``rtol``, as ``"name: basis …, expected …"``."""
        out = []
        for name, want in expected.items():
            have = float(getattr(self, name))
            if not np.isclose(have, float(want), rtol=rtol, atol=0.0):
                out.append(f"{name}: basis {have:.6g} {_SCALARS[name][0]}, expected {float(want):.6g}")
        return out

    @cached_property
    def fingerprint(self) -> str:
        """Digest of every field (:func:`tpjb.digest.content_digest`): equal for equal bases."""
        return content_digest(*(getattr(self, f.name) for f in fields(self)))

    # ------------------------------------------------------------------------------ NetCDF
    def to_dataset(self) -> xr.Dataset:
        """xarray Dataset with CF-style ``units``/``long_name`` on every variable."""
        import xarray as xr  # lazy: keeps xarray out of the solver's start-up

        ds = xr.Dataset(
            {
                "frequency": ("mode", self.frequencies_hz, {"units": "Hz",
                              "long_name": "natural frequency of the constrained pad"}),
                "modal_mass": ("mode", self.modal_mass, {
                    "units": "kg m2 rad-2 (tilt); kg (bending)",
                    "long_name": "full-pad modal mass"}),
                "modal_stiffness": ("mode", self.modal_stiffness, {
                    "units": "N m rad-2 (tilt); N m-1 (bending)",
                    "long_name": "full-pad modal stiffness"}),
                "phi_r": (("mode", "film_node"), self.phi_r, {
                    "units": "m rad-1 (tilt); 1 (bending)",
                    "long_name": "outward radial film-face displacement per unit modal coordinate"}),
                "y_lines": ("y_line", self.y_lines, {"units": "m",
                            "long_name": "film node lines: arc length on R from the leading edge"}),
                "z_lines": ("z_line", self.z_lines, {"units": "m",
                            "long_name": "film node lines: axial from the mid-plane"}),
            },
            coords={"mode": ("mode", list(self.mode_names))},
        )
        for name, (units, long_name) in _SCALARS.items():
            ds[name] = ((), float(getattr(self, name)), {"units": units, "long_name": long_name})
        ds.attrs.update({
            "Conventions": "CF-1.8",
            "title": "tpjb pad pseudo-modal basis",
            "kind": "pad_basis",
            "source": f"tpjb {tpjb.__version__} tpjb.pad.basis.build_pad_basis (Hex20 FE)",
            "history": "computed by tpjb.pad.build_pad_basis",
            "n_radial": int(self.n_radial),
            "half": int(self.half),
            "angles": self.angles,
            "pivot_width_m": float(self.pivot_width),
            "pad_axial_lines": int(self.pad_axial_lines),
            "note": "modal masses and stiffnesses are full-pad values (x2 for a half model); "
                    "phi_r is given on the film mesh's nodes",
        })
        return ds

    def to_netcdf(self, path: str | Path) -> None:
        """Write the basis to a NetCDF file (:func:`tpjb.io.netcdf.write_netcdf`, ``kind = "pad_basis"``)."""
        from tpjb.io.netcdf import write_netcdf  # lazy: keeps xarray out of the solver's start-up

        write_netcdf(self.to_dataset(), path, kind="pad_basis")

    @classmethod
    def from_dataset(cls, ds: xr.Dataset) -> PadBasis:
        kw = {name: float(ds[name].values) for name in _SCALARS}
        return cls(**kw, n_radial=int(ds.attrs["n_radial"]), half=bool(int(ds.attrs["half"])),
                   angles=str(ds.attrs.get("angles", "pad")),
                   pivot_width=float(ds.attrs.get("pivot_width_m", 0.0)),
                   pad_axial_lines=int(ds.attrs.get("pad_axial_lines", 0)),
                   y_lines=ds["y_lines"].values.copy(), z_lines=ds["z_lines"].values.copy(),
                   mode_names=tuple(str(m) for m in ds["mode"].values),
                   frequencies_hz=ds["frequency"].values.copy(),
                   modal_mass=ds["modal_mass"].values.copy(),
                   modal_stiffness=ds["modal_stiffness"].values.copy(),
                   phi_r=ds["phi_r"].values.copy())

    @classmethod
    def from_netcdf(cls, path: str | Path) -> PadBasis:
        """Read a basis written by :meth:`to_netcdf`."""
        from tpjb.io.netcdf import read_netcdf

        return cls.from_dataset(read_netcdf(path))

    # ------------------------------------------------------------------------------ NumPy file
    def to_npz(self, path: str | Path) -> None:
        """Write every field to an uncompressed ``.npz`` file (the user cache's format,
        :mod:`tpjb.cache`: read back by :meth:`from_npz` in milliseconds, without xarray)."""
        arrays = {f.name: np.asarray(getattr(self, f.name)) for f in fields(self)}
        arrays["mode_names"] = np.array(self.mode_names, dtype=str)
        with open(path, "wb") as f:           # a file object: np.savez appends ".npz" to names
            np.savez(f, **arrays)

    @classmethod
    def from_npz(cls, path: str | Path) -> PadBasis:
        """Read a basis written by :meth:`to_npz` (no pickled objects are read)."""
        with np.load(path, allow_pickle=False) as z:
            kw = {}
            for f in fields(cls):
                value = z[f.name]
                if f.name == "mode_names":
                    kw[f.name] = tuple(str(m) for m in value)
                elif value.ndim:
                    kw[f.name] = value.copy()
                else:
                    kw[f.name] = value.item()
        return cls(**kw)

    def equals(self, other: PadBasis, rtol: float = 0.0) -> bool:
        """Field-by-field comparison (arrays with ``np.allclose(rtol)``)."""
        for f in fields(self):
            a, b = getattr(self, f.name), getattr(other, f.name)
            if isinstance(a, np.ndarray):
                if a.shape != np.shape(b) or not np.allclose(a, b, rtol=rtol, atol=0):
                    return False
            elif isinstance(a, float):
                if not np.isclose(a, b, rtol=rtol, atol=0, equal_nan=True):
                    return False
            elif a != b:
                return False
        return True


def _check_film_mesh(film_mesh: FilmMesh, radius: float, arc: float, offset: float,
                     width: float) -> None:
    tol = 1e-9
    if abs(film_mesh.radius - radius) > tol * radius:
        raise ValueError(f"radius: {radius} m does not match film_mesh.radius {film_mesh.radius} m")
    if abs(film_mesh.arc_length - radius * arc) > tol * radius * arc:
        raise ValueError(f"arc: {arc} rad does not match the film mesh arc length "
                         f"{film_mesh.arc_length} m / R")
    if film_mesh.pivot_line < 0:
        raise ValueError("film_mesh: no node line on the pivot (build_film_mesh(pivot_line=True))")
    y_piv = film_mesh.y_lines[film_mesh.pivot_line]
    if abs(y_piv - offset * radius * arc) > 1e-9 * radius * arc:
        raise ValueError(f"offset: {offset} does not match the film mesh pivot line "
                         f"({y_piv / (radius * arc)})")
    w_mesh = 2 * film_mesh.z_lines[-1] if film_mesh.half else film_mesh.z_lines[-1] - film_mesh.z_lines[0]
    if abs(w_mesh - width) > tol * width:
        raise ValueError(f"width: {width} m does not match the film mesh width {w_mesh} m")


def build_pad_basis(*, radius: float, pad_clearance: float, assembled_clearance: float, arc: float,
                    offset: float, thickness: float, width: float, youngs_modulus: float,
                    poisson_ratio: float, density: float, film_mesh: FilmMesh, n_radial: int = 4,
                    n_modes: int = 2, shift: float = DEFAULT_SHIFT, angles: str = "pad",
                    static_correction: bool = False, axial_modes: str = "symmetric",
                    pivot_width: float = 0.0, pad_film_mesh: FilmMesh | None = None,
                    return_mesh: bool = False) -> PadBasis | tuple[PadBasis, PadMesh]:
    """Pseudo-modal basis of a tilting pad (tilt + n_modes − 1 bending modes).

    Parameters
    ----------
    radius : journal radius R [m].
    pad_clearance : C_p = R_s − R [m]. assembled_clearance : C_b [m].
    arc : pad arc α0 [rad]. offset : pivot offset γ (fraction of the arc from the leading edge).
    thickness : pad thickness Δs [m]. width : full pad width L [m].
    youngs_modulus [Pa], poisson_ratio [-], density [kg/m³] : pad material.
    film_mesh : the bearing's Q8 film mesh of one pad (half or full), with a pivot node line; the pad
        mesh's film face is this mesh.
    n_radial : Hex20 elements through the thickness.
    n_modes : basis size including the tilt (1 = rigid pad).
    shift : eigsh shift σ < 0 [rad²/s²].
    angles : film-face node placement, see :func:`tpjb.mesh.pad.build_pad_mesh` ("pad" default;
        "bearing" makes phi_r[0] exactly −R_piv sin φ).
    static_correction : append one static-correction vector ("static1"): the static response to
        the film-like pressure :func:`~tpjb.pad.modes.representative_pressure`, M- and
        K-orthogonal to the modes (docs/pads.md); n_modes + 1 coordinates in total.
    axial_modes : "symmetric" (default: on a full pad, skip the antisymmetric twisting modes so that
        it gives the half model's basis) or "all" (full pad only), see
        :func:`~tpjb.pad.modes.pseudo_modal_basis`.
    pivot_width : 0 (default, the line pivot of docs/pads.md) or the width [m] of a frictionless
        rigid contact strip on the back (makes the bending modes mesh-convergent; docs/pads.md).
    pad_film_mesh : the film mesh of the same pad to mesh the pad on instead of ``film_mesh`` (same
        circumferential node lines, fewer axial ones: the bending modes do not change with the axial
        mesh, docs/pads.md "Axially coarser pad mesh"); ``phi_r`` is interpolated from its nodes to
        ``film_mesh``'s by the Q8 shape functions (:func:`tpjb.mesh.transfer.film_transfer`).
    return_mesh : also return the :class:`PadMesh` (for conduction/thermal models on the same mesh;
        with ``pad_film_mesh``, the mesh on that one).

    Returns
    -------
    PadBasis (and the PadMesh if ``return_mesh``).
    """
    _check_film_mesh(film_mesh, radius, arc, offset, width)
    pad_film = film_mesh if pad_film_mesh is None else pad_film_mesh
    if pad_film is not film_mesh:
        _check_film_mesh(pad_film, radius, arc, offset, width)
        if pad_film.half != film_mesh.half or not np.array_equal(pad_film.y_lines, film_mesh.y_lines):
            raise ValueError("pad_film_mesh: needs the film mesh's symmetry and circumferential node lines")
    t0 = time.perf_counter()
    mesh = build_pad_mesh(pad_film, pad_clearance=pad_clearance,
                          assembled_clearance=assembled_clearance, thickness=thickness,
                          n_radial=n_radial, angles=angles, pivot_width=pivot_width)
    t1 = time.perf_counter()
    K, M = elasticity_matrices(mesh, youngs_modulus, poisson_ratio, density)
    t2 = time.perf_counter()
    static = representative_pressure(mesh)[None] if static_correction else None
    modes = pseudo_modal_basis(mesh, K, M, n_modes, shift, static_pressures=static,
                               axial_modes=axial_modes)
    t3 = time.perf_counter()
    log.info("pad basis: %d Hex20 elements, %d dofs; mesh %.2f s, assembly %.2f s, "
             "eigensolve (%d modes) %.2f s", mesh.n_elements, 3 * mesh.n_nodes, t1 - t0, t2 - t1,
             n_modes, t3 - t2)
    f = mesh.volume_factor
    pad_mass = f * density * float(hex20.volumes(mesh.coords, mesh.conn).sum())
    phi_r = modes.phi_r
    if pad_film is not film_mesh:
        from tpjb.mesh.transfer import film_transfer

        phi_r = np.ascontiguousarray((film_transfer(pad_film, film_mesh) @ phi_r.T).T)
    names = (("tilt",) + tuple(f"bending{k}" for k in range(1, n_modes))
             + (("static1",) if static_correction else ()))
    basis = PadBasis(
        radius=float(radius), pad_clearance=float(pad_clearance),
        assembled_clearance=float(assembled_clearance), arc=float(arc), offset=float(offset),
        thickness=float(thickness), width=float(width), youngs_modulus=float(youngs_modulus),
        poisson_ratio=float(poisson_ratio), density=float(density), n_radial=int(n_radial),
        half=bool(film_mesh.half), y_lines=np.array(film_mesh.y_lines),
        z_lines=np.array(film_mesh.z_lines), mode_names=names,
        frequencies_hz=modes.frequencies_hz, modal_mass=f * modes.modal_mass,
        modal_stiffness=f * modes.modal_stiffness, phi_r=phi_r, r_pivot=mesh.r_pivot,
        pad_mass=pad_mass, tilt_eigenvalue=float(modes.eigenvalues[0]),
        tilt_shape_error=modes.tilt_shape_error, angles=angles, pivot_width=float(pivot_width),
        pad_axial_lines=0 if pad_film is film_mesh else len(pad_film.z_lines))
    return (basis, mesh) if return_mesh else basis
