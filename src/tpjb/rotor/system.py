"""The rotor–bearing system at a speed: global matrices with the bearings' pad DOFs (paper eq. 11).

``M_g q'' + (C_g + Ω G_g) q' + K_g q = f_g`` with ``q_g = (q_r, q_s)``: the rotor coordinates
followed by each bearing's pad coordinates in support order (docs/theory/coefficients.md). Each bearing's
coefficient set (``dofs = x, y, pad…``, force ``−K q − C q' − M q''``) is added at its node's
(x, y) rows and columns and at its appended pad rows and columns. With ``reduced=True`` each set is
condensed to its 2×2 journal impedance at the given frequency (synchronous by default) and no pad
coordinates are appended.

Optionally the rotor coordinates are reduced by Craig–Bampton (``cb_modes``): the x and y of every
support node stay physical, the rest is represented by the lowest fixed-interface modes and the
static constraint modes. The reduced system is exact at Ω = 0 for the statics and converges fast
for the low modes; it makes a 50-speed Campbell diagram of the compressor cheap. Mode shapes are
recovered to all rotor coordinates through the basis ``T``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla

from tpjb.coefficients import BearingCoefficients
from tpjb.rotor.bearings import Support
from tpjb.rotor.model import (
    GRAVITY,
    RayleighDamping,
    Rotor,
    RotorMatrices,
    assemble,
    rayleigh_damping,
)
from tpjb.rotor.statics import StaticLoads, bearing_reactions
from tpjb.units import RPM


@dataclass(frozen=True)
class SystemMatrices:
    """Global matrices at one speed.

    Attributes
    ----------
    M, C, G, K : (n, n); C is rotor Rayleigh damping + bearing damping, without Ω G
    n_rotor : number of (possibly reduced) rotor coordinates, which come first
    T : (rotor.n_dofs, n_rotor) map from rotor coordinates to all rotor DOFs (identity if unreduced)
    dofs : labels of the appended pad coordinates, ``"<support>:<dof>"``
    speed_rpm : the speed the bearing coefficients belong to
    """

    M: np.ndarray
    C: np.ndarray
    G: np.ndarray
    K: np.ndarray
    n_rotor: int
    T: np.ndarray
    dofs: tuple[str, ...]
    speed_rpm: float

    @property
    def omega(self) -> float:
        """Spin speed Ω [rad/s]."""
        return self.speed_rpm * RPM

    def impedance(self, s: complex) -> np.ndarray:
        """``K + s (C + Ω G) + s² M``."""
        return self.K + s * (self.C + self.omega * self.G) + s * s * self.M

    def rotor_shape(self, v: np.ndarray) -> np.ndarray:
        """Rotor DOFs (all nodes) of a global vector (or columns of a matrix)."""
        return self.T @ v[: self.n_rotor]


@dataclass
class RotorSystem:
    """A rotor on its supports, ready to be assembled at any speed and injection pressure.

    Parameters
    ----------
    rotor : geometry and inertia
    supports : bearings, seals, other linear supports
    zeta : Rayleigh damping ratio on the first two flexible free–free modes
    cb_modes : number of Craig–Bampton fixed-interface modes (None: full rotor coordinates)
    g : gravity [m/s²]
    """

    rotor: Rotor
    supports: Sequence[Support]
    zeta: float = 0.001
    cb_modes: int | None = None
    g: float = GRAVITY
    mats: RotorMatrices = field(init=False)
    damping: RayleighDamping = field(init=False)
    statics: StaticLoads = field(init=False)

    def __post_init__(self) -> None:
        self.supports = tuple(self.supports)
        self.mats = assemble(self.rotor)
        self.damping = rayleigh_damping(self.rotor, self.mats, self.zeta)
        carrying = [s.node for s in self.supports if s.carries_load]
        self.statics = bearing_reactions(self.rotor, sorted(set(carrying)), self.mats, self.g)
        n = self.rotor.n_dofs
        D = self.damping.matrix(self.mats)
        if self.cb_modes is None:
            T = np.eye(n)
        else:
            T = craig_bampton_basis(self.rotor, self.mats,
                                    sorted({s.node for s in self.supports}), self.cb_modes)
        self._T = T
        self._Mr, self._Kr, self._Gr, self._Dr = (T.T @ A @ T for A in
                                                  (self.mats.M, self.mats.K, self.mats.G, D))

    @property
    def loads_n(self) -> np.ndarray:
        """Static load of each support in support order [N] (0 for supports not carrying load)."""
        by_node = dict(zip(self.statics.nodes, self.statics.loads_n, strict=True))
        count = {nd: sum(1 for s in self.supports if s.carries_load and s.node == nd) for nd in by_node}
        return np.array([by_node[s.node] / count[s.node] if s.carries_load else 0.0
                         for s in self.supports])

    def coefficients(self, speed_rpm: float, p_inj_bar: float = 0.0) -> list[BearingCoefficients]:
        """Each support's coefficient set at the speed, with its static load."""
        return [s.model.coefficients(speed_rpm, float(w), p_inj_bar)
                for s, w in zip(self.supports, self.loads_n, strict=True)]

    def matrices(self, speed_rpm: float, p_inj_bar: float = 0.0, *, reduced: bool = False,
                 frequency: float | None = None,
                 extra: Sequence[tuple[int, BearingCoefficients]] = (),
                 coefficients: Sequence[BearingCoefficients] | None = None) -> SystemMatrices:
        """Assemble the global matrices at a speed.

        Parameters
        ----------
        speed_rpm : spin speed [rpm]; the bearings are evaluated there
        p_inj_bar : injection pressure [bar]
        reduced : condense each bearing to 2×2 at ``frequency``
        frequency : condensation frequency [rad/s]; default the synchronous Ω
        extra : additional (node, coefficients) supports, e.g. an API cross-coupled stiffness
        coefficients : precomputed support coefficient sets (skip the bearing models)
        """
        coefs = list(self.coefficients(speed_rpm, p_inj_bar) if coefficients is None else coefficients)
        nodes = [s.node for s in self.supports] + [nd for nd, _ in extra]
        names = [s.name or f"support{i + 1}" for i, s in enumerate(self.supports)]
        names += [f"extra{i + 1}" for i in range(len(extra))]
        coefs += [c for _, c in extra]
        if reduced:
            w = speed_rpm * RPM if frequency is None else float(frequency)
            coefs = [_reduce(c, w) for c in coefs]
        nr = self._Mr.shape[0]
        n_pad = sum(c.n_pad_dofs for c in coefs)
        n = nr + n_pad
        M, C, G, K = (np.zeros((n, n)) for _ in range(4))
        M[:nr, :nr], C[:nr, :nr], G[:nr, :nr], K[:nr, :nr] = self._Mr, self._Dr, self._Gr, self._Kr
        labels: list[str] = []
        col = nr
        for nd, name, c in zip(nodes, names, coefs, strict=True):
            P = np.zeros((len(c.dofs), n))
            i = self.rotor.index(nd)
            P[0, :nr] = self._T[4 * i]
            P[1, :nr] = self._T[4 * i + 1]
            m = c.n_pad_dofs
            P[2:, col:col + m] = np.eye(m)
            labels += [f"{name}:{d}" for d in c.dofs[2:]]
            col += m
            K += P.T @ c.K @ P
            C += P.T @ c.C @ P
            M += P.T @ c.M @ P
        return SystemMatrices(M=M, C=C, G=G, K=K, n_rotor=nr, T=self._T, dofs=tuple(labels),
                              speed_rpm=float(speed_rpm))


def _reduce(c: BearingCoefficients, omega: float) -> BearingCoefficients:
    K, C = c.reduced(omega)
    return BearingCoefficients(dofs=("x", "y"), K=K, C=C, M=np.zeros((2, 2)))


def craig_bampton_basis(rotor: Rotor, mats: RotorMatrices, boundary_nodes: Sequence[int],
                        n_modes: int) -> np.ndarray:
    """Craig–Bampton basis ``T`` (rotor.n_dofs × (2 n_b + n_modes)).

    Boundary coordinates are x, y of ``boundary_nodes`` (kept physical, first in the reduced
    vector, node order); the interior is spanned by the static constraint modes
    ``−K_ii⁻¹ K_ib`` and the ``n_modes`` lowest fixed-interface modes of ``(K_ii, M_ii)``
    (mass-normalised). Needs the boundary to restrain the rigid-body motion (two or more nodes).
    """
    n = rotor.n_dofs
    b = np.array([rotor.dof(nd, w) for nd in boundary_nodes for w in ("x", "y")])
    mask = np.ones(n, bool)
    mask[b] = False
    i = np.flatnonzero(mask)
    Kii, Kib = mats.K[np.ix_(i, i)], mats.K[np.ix_(i, b)]
    Mii = mats.M[np.ix_(i, i)]
    psi = -sla.solve(Kii, Kib, assume_a="sym")
    k = min(int(n_modes), i.size)
    _, phi = sla.eigh(Kii, Mii, subset_by_index=[0, k - 1])
    T = np.zeros((n, b.size + k))
    T[b, np.arange(b.size)] = 1.0
    T[np.ix_(i, np.arange(b.size))] = psi
    T[np.ix_(i, b.size + np.arange(k))] = phi
    return T
