"""Pad conduction coupled to the film through cross-film conduction (conductive-wall model,
``docs/theory/energy.md`` §7).

The film temperature varies across the film as the quadratic that takes the journal temperature T_j
at the journal, the pad-face temperature T_p at the pad and has the film's thickness-averaged
temperature T̄ as its mean. Its wall gradients give the heat flux into the pad face

    q_p = (k_c/h) (6 T̄ − 2 T_j − 4 T_p) = (2/3)·α (T̄ − T_p) + (1/3)·α (T̄ − T_j),   α = 6 k_c/h,

while the film loses α (T̄ − T_p) + α (T̄ − T_j) (the film side, :class:`tpjb.film.energy.FilmEnergy`
with ``pad_nusselt = journal_nusselt = 6``). The pad's film face is therefore a Robin face with the
coefficient (2/3)α and a source from T̄ and T_j, discretised with the film's own Galerkin matrix
M = ∫ α N_a N_b dA (:meth:`FilmEnergy.pad_coupling_matrix`) on the film-face nodes, which are the pad
mesh's film nodes: whatever the film loses the pad and the journal receive, to round-off. The other
faces keep the paper's conditions: mixing temperature on the leading-edge face, supply temperature
on the back, trailing edge, side and symmetry plane adiabatic.

α changes with h at every outer iteration, and refactorising the 3-D pad (0.5 s on the paper mesh)
each time would dominate the solve. The system (K + E (2/3)M Eᵀ) T = b is solved instead by
preconditioned conjugate gradients, all pads at once, with the preconditioner K + M_ref factorised
once per bearing (uniform α_ref = 4 k_c/C_b on the pad face), warm-started from the previous
temperatures.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from tpjb.mesh.pad import PadMesh
from tpjb.pad.conduction import PadConduction

#: the pad face's share of the film's loss coefficient α = 6 k_c/h in the quadratic profile
PAD_SHARE = 2.0 / 3.0


@dataclass(frozen=True)
class CoupledPadTemperatures:
    """Result of one coupled pad solve (all pads).

    Attributes
    ----------
    temperature : (P, n_nodes) nodal pad temperatures [°C].
    face_temperature : (P, n_film_nodes) pad-face temperature T_p in film-node order [°C].
    heat_from_film : (P,) heat conducted from the film into each full pad [W].
    heat_out_back, heat_out_leading : (P,) heat leaving each full pad through its back and
        leading-edge faces [W] (equal to ``heat_from_film`` in sum, to the solver tolerance).
    iterations : conjugate-gradient iterations taken. residual : largest relative residual left.
    """

    temperature: np.ndarray
    face_temperature: np.ndarray
    heat_from_film: np.ndarray
    heat_out_back: np.ndarray
    heat_out_leading: np.ndarray
    iterations: int
    residual: float


class FilmCoupledConduction:
    """Factorised preconditioner and operator of the film-coupled pad conduction problem.

    Parameters
    ----------
    mesh : pad mesh whose film face carries the film-mesh nodes.
    conductivity : k_p [W/(m K)].
    alpha_ref : uniform face coefficient of the preconditioner [W/(m² K)] (a typical (2/3)α).
    dirichlet : faces at prescribed temperature, ``("leading", "back")`` (the paper's) or
        ``("back",)`` (leading-edge face adiabatic; used for the closed-form check).
    """

    def __init__(self, mesh: PadMesh, conductivity: float, alpha_ref: float, *,
                 dirichlet: tuple[str, ...] = ("leading", "back")) -> None:
        if "back" not in dirichlet or not set(dirichlet) <= {"leading", "back"}:
            raise ValueError(f"dirichlet must be ('leading', 'back') or ('back',), got {dirichlet}")
        if not alpha_ref > 0:
            raise ValueError(f"alpha_ref must be > 0, got {alpha_ref}")
        self.mesh = mesh
        self.base = PadConduction(mesh, conductivity, dirichlet=tuple(dirichlet),
                                  robin={"film": float(alpha_ref)})
        self.K = self.base.K_conduction
        self.face = mesh.film_to_pad
        self.free = self.base.free
        self.fixed = self.base.fixed
        owner = self.base.owner
        names = self.base.dirichlet
        self._back = owner == names.index("back")
        self._leading = (owner == names.index("leading") if "leading" in names
                         else np.zeros(mesh.n_nodes, dtype=bool))

    def solve(self, coupling: list[sp.spmatrix], T_film: np.ndarray, T_journal: float,
              T_leading: np.ndarray, T_back: float, T_start: np.ndarray | None = None, *,
              rtol: float = 1e-9, max_iter: int = 200) -> CoupledPadTemperatures:
        """Pad temperatures for the film state of every pad.

        Parameters
        ----------
        coupling : P matrices M = ∫ α N_a N_b dA (n_film, n_film) of the film mesh [W/K].
        T_film : (P, n_film) thickness-averaged film temperature T̄ [°C].
        T_journal : journal temperature T_j [°C].
        T_leading : (P,) mixing temperature of each pad's leading-edge face [°C].
        T_back : back-face temperature [°C] (the supply temperature).
        T_start : (P, n_nodes) starting temperatures (warm start), default the preconditioner's
            solution.
        rtol : relative residual ‖r‖/‖b‖ of the conjugate gradients.
        """
        m = self.mesh
        Tf = np.atleast_2d(np.asarray(T_film, dtype=float))
        P = Tf.shape[0]
        if len(coupling) != P:
            raise ValueError(f"{len(coupling)} coupling matrices for {P} film temperature fields")
        Tl = np.broadcast_to(np.asarray(T_leading, dtype=float), (P,))
        F, free, fixed = self.face, self.free, self.fixed
        Mp = [PAD_SHARE * sp.csr_matrix(Mk) for Mk in coupling]
        # q_p = α (T̄ − T_j/3) − (2/3) α T_p:  source E M (T̄ − T_j/3), matrix E (2/3)M Eᵀ
        src = np.zeros((m.n_nodes, P))
        for k, Mk in enumerate(coupling):
            src[F, k] = Mk @ (Tf[k] - T_journal / 3.0)      # ∫α(T̄ − T_j/3): (2/3+1/3)T̄ − (1/3)T_j
        Tfix = np.empty((m.n_nodes, P))
        Tfix[:] = np.nan
        Tfix[self._back] = T_back
        Tfix[self._leading] = Tl[None, :]

        def apply(X: np.ndarray) -> np.ndarray:           # A X on full vectors (n_nodes, P)
            Y = self.K @ X
            for k in range(P):
                Y[F, k] += Mp[k] @ X[F, k]
            return Y

        T = np.zeros((m.n_nodes, P))
        T[fixed] = Tfix[fixed]
        if T_start is not None:
            T[free] = np.asarray(T_start, dtype=float).T[free]
        else:
            T[free] = self.base.factor.solve(src[free] - self.base.K_free_fixed @ T[fixed])
        r = (src - apply(T))[free]
        bnorm = np.maximum(np.linalg.norm((src - apply(np.where(np.isnan(Tfix), 0.0, Tfix)))[free],
                                          axis=0), 1e-300)
        z = self.base.factor.solve(r)
        p = z.copy()
        rz = np.einsum("ij,ij->j", r, z)
        it, rel = 0, float(np.max(np.linalg.norm(r, axis=0) / bnorm))
        Pfull = np.zeros((m.n_nodes, P))
        while rel > rtol and it < max_iter:
            it += 1
            Pfull[free] = p
            Ap = apply(Pfull)[free]
            pAp = np.einsum("ij,ij->j", p, Ap)
            a = np.where(pAp > 0, rz / np.where(pAp > 0, pAp, 1.0), 0.0)
            T[free] += p * a
            r -= Ap * a
            rel = float(np.max(np.linalg.norm(r, axis=0) / bnorm))
            if rel <= rtol:
                break
            z = self.base.factor.solve(r)
            rz_new = np.einsum("ij,ij->j", r, z)
            p = z + p * (rz_new / np.where(rz != 0, rz, 1.0))
            rz = rz_new
        # heat balances (full pad): film face in, back and leading faces out (nodal reactions)
        react = apply(T) - src                               # = heat out of the pad at fixed nodes
        vf = m.volume_factor
        qin = np.array([float(np.sum(coupling[k] @ (Tf[k] - T_journal / 3.0))
                              - np.sum(Mp[k] @ T[F, k])) for k in range(P)])
        return CoupledPadTemperatures(
            temperature=T.T.copy(), face_temperature=T[F].T.copy(), heat_from_film=vf * qin,
            heat_out_back=-vf * react[self._back].sum(axis=0),
            heat_out_leading=-vf * react[self._leading].sum(axis=0),
            iterations=it, residual=rel)
