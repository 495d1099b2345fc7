"""Pad eigenmodes and the pseudo-modal basis (paper eq. 6–7; docs/pads.md).

Eigenmodes of the constrained pad (line pivot, symmetry plane) by shift-invert Lanczos
(``scipy.sparse.linalg.eigsh``) with a *negative* shift σ, so that K − σM is positive definite
although K is singular (the tilt). The shift-invert operator is the nested-dissection LU of
:mod:`tpjb.pad.linalg`.

Pseudo-modal basis V (columns), all fields of the *modelled* part of the pad:

- column 0, the rigid tilt: the analytic rotation of 1 rad about the pivot line, positive CCW
  (+z, the rotation sense); so its coordinate is the tilt angle δ [rad], its film-face radial
  component is −R_piv sin φ_X (outward from the journal positive; φ_X the film node's angle about the
  bearing centre), and its modal mass is the moment of inertia about the pivot line. The computed
  first eigenvector is checked against it (``tilt_shape_error``).
- columns 1…: bending eigenmodes, M-orthogonalised against the tilt and each other, scaled to unit
  maximum |radial displacement| on the film face (sign: that entry positive, i.e. away from the
  journal), so their coordinates are in metres.

Modal mass and stiffness are diag(VᵀMV), diag(VᵀKV) of the modelled part; a half model's values are
half the full pad's (:mod:`tpjb.pad.basis` reports full-pad values).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

from tpjb.mesh.pad import PadMesh
from tpjb.pad.elasticity import Reduction
from tpjb.pad.linalg import SparseFactor
from tpjb.progress import progress

DEFAULT_SHIFT = -(2 * np.pi * 1000.0) ** 2
"""Default eigsh shift σ [rad²/s²]: −(2π·1 kHz)², well below the first bending mode (~10 kHz)."""


@dataclass(frozen=True)
class PadModes:
    """Pseudo-modal basis of the modelled part of a pad.

    Attributes
    ----------
    eigenvalues : (n_modes,) ω² of the constrained FE model [rad²/s²], ascending (tilt ≈ 0 first).
    shapes : (3 n_nodes, n_modes) basis vectors V (dof = 3·node + component) [m per unit coordinate].
    modal_mass : (n_modes,) diag(VᵀMV) of the modelled part [kg m²/rad² for the tilt, kg otherwise].
    modal_stiffness : (n_modes,) diag(VᵀKV) of the modelled part [N m/rad², N/m].
    phi_r : (n_modes, n_film_nodes) outward radial film-face displacement of each basis vector
        [m/rad for the tilt, m/m otherwise], film-node order.
    tilt_shape_error : ‖v₁ − c t‖_M / ‖c t‖_M of the first eigenvector v₁ against the analytic tilt t.
    offdiagonal : max |VᵀMV − diag| relative to the diagonal (orthogonality check).
    """

    eigenvalues: np.ndarray
    shapes: np.ndarray
    modal_mass: np.ndarray
    modal_stiffness: np.ndarray
    phi_r: np.ndarray
    tilt_shape_error: float
    offdiagonal: float

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Natural frequencies of the basis vectors √(k/m)/2π [Hz] (tilt ≈ 0)."""
        return np.sqrt(np.maximum(self.modal_stiffness / self.modal_mass, 0.0)) / (2 * np.pi)


def film_radial(mesh: PadMesh, u: np.ndarray) -> np.ndarray:
    """Outward radial film-face component of displacement field(s) u (3 n_nodes[, k]) → (n_film[, k])."""
    e = mesh.film_radial_directions()
    uf = np.asarray(u).reshape(mesh.n_nodes, 3, *np.shape(u)[1:])[mesh.film_to_pad]
    return np.einsum("fc,fc...->f...", e, uf)


def _shift_invert(mesh: PadMesh, K: sp.spmatrix, M: sp.spmatrix, shift: float):
    if not shift < 0:
        raise ValueError(f"shift must be negative (K is singular), got {shift}")
    red = Reduction(mesh)
    Kr, Mr = red.matrix(K), red.matrix(M)
    return red, Kr, Mr, SparseFactor((Kr - shift * Mr).tocsc(), red.perm)


def eigenmodes(mesh: PadMesh, K: sp.spmatrix, M: sp.spmatrix, n_modes: int,
               shift: float = DEFAULT_SHIFT, _si=None) -> tuple[np.ndarray, np.ndarray]:
    """Lowest ``n_modes`` eigenpairs of the constrained pad.

    Returns eigenvalues (n_modes,) [rad²/s²] ascending and M-orthonormal eigenvectors
    (3 n_nodes, n_modes) with zeros at the constrained unknowns.
    """
    if n_modes < 1:
        raise ValueError(f"n_modes must be >= 1, got {n_modes}")
    red, Kr, Mr, fac = _si if _si is not None else _shift_invert(mesh, K, M, shift)
    ncv = min(Kr.shape[0] - 1, max(2 * n_modes + 4, 3 * n_modes))   # fewer solves than the default
    # a fixed start vector (ARPACK's own is random): the same modes to the last bit on every run, so
    # that a pipeline run is reproducible; a generic one (not, e.g., all ones, which is orthogonal to
    # the modes antisymmetric about the pad's mid-plane)
    v0 = np.random.default_rng(20121).standard_normal(Kr.shape[0])
    w, v = sla.eigsh(Kr, k=n_modes, M=Mr, sigma=shift, which="LM", OPinv=fac.operator(), ncv=ncv, v0=v0)
    order = np.argsort(w)
    return w[order], red.expand(v[:, order])


def representative_pressure(mesh: PadMesh) -> np.ndarray:
    """Film-like pressure shape p = sin(π s) cos(π z/L) (s = y/(R α0), z from the mid-plane), zero
    on the leading, trailing and side edges; the default load of the static-correction vector."""
    x = mesh.coords[mesh.film_to_pad]
    psi = np.arctan2(x[:, 1], x[:, 0] + mesh.shift)
    s = (psi - psi.min()) / (psi.max() - psi.min())
    L = 2 * np.abs(x[:, 2]).max() if mesh.half else x[:, 2].max() - x[:, 2].min()
    return np.sin(np.pi * s) * np.cos(np.pi * x[:, 2] / L)


def static_response(mesh: PadMesh, K: sp.spmatrix, M: sp.spmatrix, force: np.ndarray,
                    shift: float = DEFAULT_SHIFT, _si=None, rtol: float = 1e-11,
                    max_iter: int = 60) -> np.ndarray:
    """Static displacement (3 n_nodes,) [m] under nodal forces (3 n_nodes,) [N], inertia relief.

    The force's moment about the pivot line is balanced by the pad's rotational inertia (its tilt
    component removed: f' = f − M t (tᵀf)/(tᵀMt)), K u = f' is solved by the shift-invert factor,
    u ← (K − σM)⁻¹ (f' − σ M u) (contraction |σ|/(λ₂ − σ) ≈ 10⁻² per step), and the tilt is removed
    from u (M-orthogonal projection).
    """
    red, Kr, Mr, fac = _si if _si is not None else _shift_invert(mesh, K, M, shift)
    t = red.tilt()
    Mt = Mr @ t
    tMt = float(t @ Mt)
    f = red.vector(force)
    f = f - Mt * (t @ f) / tMt
    u = np.zeros_like(f)
    for _ in range(max_iter):
        u = fac.solve(f - shift * (Mr @ u))
        u -= t * (Mt @ u) / tMt
        if np.linalg.norm(Kr @ u - f) <= rtol * np.linalg.norm(f):
            break
    else:
        raise RuntimeError("static_response: the shift-invert iteration did not converge")
    return red.expand(u)


def mirror_dofs(mesh: PadMesh) -> tuple[np.ndarray, np.ndarray]:
    """Mirror z → −z of a full pad as a dof permutation and sign: (Pu)[d] = sign[d] u[perm[d]].

    Requires node lines symmetric about the mid-plane; raises otherwise.
    """
    g = mesh.grid_index
    zl = mesh.coords[g[0, :, 0], 2]                     # every z line has a node at i = k = 0
    if mesh.half or not np.allclose(zl, -zl[::-1], rtol=0, atol=1e-12 * np.abs(zl).max()):
        raise ValueError("axial_modes: 'symmetric' on a full pad needs z node lines symmetric about "
                         "the mid-plane (use axial_modes='all' for this mesh)")
    ok = g >= 0
    mirror = np.empty(mesh.n_nodes, dtype=np.int64)
    mirror[g[ok]] = g[:, ::-1, :][ok]
    perm = (3 * mirror[:, None] + np.arange(3)).ravel()
    sign = np.tile([1.0, 1.0, -1.0], mesh.n_nodes)
    return perm, sign


def pseudo_modal_basis(mesh: PadMesh, K: sp.spmatrix, M: sp.spmatrix, n_modes: int,
                       shift: float = DEFAULT_SHIFT,
                       static_pressures: np.ndarray | None = None,
                       axial_modes: str = "symmetric") -> PadModes:
    """Tilt + (n_modes − 1) bending modes [+ static-correction vectors], normalised as in the
    module docstring.

    ``static_pressures`` : optional (n_static, n_film_nodes) film pressures [Pa] (film-node order);
    for each, the static response (:func:`static_response` of the consistent film load) is appended,
    M-orthogonalised against the modes; a Rayleigh–Ritz step on these vectors keeps VᵀMV and VᵀKV
    diagonal (eigenvectors are K-orthogonal to anything M-orthogonal to them). They capture the
    static deflection that truncated bending modes miss (docs/pads.md); their "frequencies" are
    Rayleigh quotients. For ``n_modes == 1`` and no static vectors no eigensolve is done: the basis is
    the analytic tilt, ``eigenvalues`` holds its Rayleigh quotient and ``tilt_shape_error`` is NaN.

    ``axial_modes`` : "symmetric" (default) keeps only modes symmetric about the mid-plane — all of a
    half model's modes are; on a full pad the antisymmetric (twisting) modes, which a symmetric film
    pressure does not excite, are skipped so that the full pad gives the half model's basis
    (docs/conventions.md). "all" keeps every mode (full pad: e.g. for a misaligned journal).
    """
    if axial_modes not in ("symmetric", "all"):
        raise ValueError(f"axial_modes: must be 'symmetric' or 'all', got {axial_modes!r}")
    from tpjb.pad.elasticity import film_pressure_load

    t = mesh.tilt_field().ravel()
    Mt = M @ t
    tMt = float(t @ Mt)
    n_static = 0 if static_pressures is None else int(np.atleast_2d(static_pressures).shape[0])
    if n_modes < 1:
        raise ValueError(f"n_modes must be >= 1, got {n_modes}")
    if n_modes == 1 and n_static == 0:
        V = t[:, None]
        m0, k0 = tMt, float(t @ (K @ t))
        return PadModes(eigenvalues=np.array([k0 / m0]), shapes=V, modal_mass=np.array([m0]),
                        modal_stiffness=np.array([k0]), phi_r=film_radial(mesh, V).T.copy(),
                        tilt_shape_error=float("nan"), offdiagonal=0.0)
    si = _shift_invert(mesh, K, M, shift)
    mirror = None
    if axial_modes == "symmetric" and not mesh.half:
        try:
            mirror = mirror_dofs(mesh)
        except ValueError:
            warnings.warn("axial_modes='symmetric': the full pad's z node lines are not symmetric "
                          "about the mid-plane, so modes cannot be classified; keeping all modes "
                          "(use an even number of axial elements for a symmetric mesh)",
                          UserWarning, stacklevel=2)
    if mirror is None:
        w, v = eigenmodes(mesh, K, M, n_modes, shift, _si=si)
    else:
        perm, sign = mirror
        k = 2 * n_modes + 2
        while True:
            w, v = eigenmodes(mesh, K, M, k, shift, _si=si)
            Mv = M @ v
            parity = np.einsum("dk,dk->k", Mv, sign[:, None] * v[perm])   # vᵀ M P v
            keep = np.nonzero(parity > 0.5)[0]
            if len(keep) >= n_modes or k >= 8 * n_modes + 8:
                break
            k *= 2
        if len(keep) < n_modes:
            raise RuntimeError(f"only {len(keep)} symmetric modes among the lowest {k}")
        w, v = w[keep[:n_modes]], v[:, keep[:n_modes]]
    c = float(Mt @ v[:, 0]) / tMt
    dv = v[:, 0] - c * t
    tilt_err = float(np.sqrt(abs(dv @ (M @ dv)) / (c * c * tMt)))
    cols = [t] + [v[:, k] for k in range(1, n_modes)]
    if n_static:
        S = np.column_stack([static_response(mesh, K, M, film_pressure_load(mesh, p), shift, _si=si)
                             for p in progress(np.atleast_2d(static_pressures), desc="pad static responses")])
        Vm = np.column_stack(cols)
        S -= Vm @ np.linalg.solve(Vm.T @ (M @ Vm), Vm.T @ (M @ S))
        ks, ms = S.T @ (K @ S), S.T @ (M @ S)
        from scipy.linalg import eigh
        lam, Q = eigh(0.5 * (ks + ks.T), 0.5 * (ms + ms.T))
        S = S @ Q
        cols += [S[:, k] for k in range(n_static)]
        w = np.concatenate([w[:n_modes], lam])
    n_tot = len(cols)
    V = np.empty((3 * mesh.n_nodes, n_tot))
    MV = np.empty_like(V)
    V[:, 0] = t
    MV[:, 0] = Mt
    for k in range(1, n_tot):  # a handful of vectors: Gram–Schmidt in the M inner product
        x = cols[k].copy()
        for m in range(k):
            x -= V[:, m] * (float(MV[:, m] @ x) / float(MV[:, m] @ V[:, m]))
        r = film_radial(mesh, x)
        i = int(np.argmax(np.abs(r)))
        V[:, k] = x / r[i]
        MV[:, k] = M @ V[:, k]
    KV = K @ V
    mm = V.T @ MV
    kk = V.T @ KV
    diag_m = np.diag(mm).copy()
    off = mm - np.diag(diag_m)
    offrel = float(np.max(np.abs(off) / np.sqrt(np.outer(diag_m, diag_m)))) if n_tot > 1 else 0.0
    return PadModes(eigenvalues=w[:n_tot], shapes=V, modal_mass=diag_m,
                    modal_stiffness=np.diag(kk).copy(), phi_r=film_radial(mesh, V).T.copy(),
                    tilt_shape_error=tilt_err, offdiagonal=offrel)
