"""Thermal distortion of the pad and thermal growth of the shaft (paper eq. 9, §2.4;
docs/conventions.md, docs/pads.md).

Pad: the thermal strain ε_th = α_p (T − T_ref)[1,1,1,0,0,0] gives the load f_th = ∫ Bᵀ D ε_th dV;
K u = f_th is solved with the pivot-line and symmetry constraints of :mod:`tpjb.pad.elasticity`.
K is singular in the tilt direction, but a thermal load is self-equilibrated (B annihilates rigid
motions, so tᵀ f_th = 0): one temporary extra constraint (u_x' = 0 at the back-face leading-edge node
on the mid-plane) makes the system regular, and the tilt it adds is then removed by the M-orthogonal
projection u ← u − t (tᵀ M u)/(tᵀ M t), t the rigid tilt field. The film-face *outward radial*
component of u is what enters h (docs/conventions.md). The factorisation is built once per mesh and
material, on the first solve, and reused for every temperature field.

T_ref is the temperature at which the clearances are given (default, docs/pads.md: the supply
temperature); the caller passes it.

Shaft: ΔR_sh = α_sh R (T_shaft − T_ref), the uniform radial growth of the journal, which *reduces* h.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from tpjb.fem import hex20
from tpjb.fem.assembly import Assembler
from tpjb.mesh.pad import PadMesh
from tpjb.pad.elasticity import Reduction, elasticity_matrices
from tpjb.pad.linalg import RecyclingSolver, SparseFactor
from tpjb.pad.modes import film_radial


def shaft_thermal_growth(radius: float, expansion: float, shaft_temperature: float,
                         reference_temperature: float) -> float:
    """Radial thermal growth of the journal ΔR_sh = α_sh R (T_shaft − T_ref) [m] (paper eq. 9).

    Parameters
    ----------
    radius : journal radius R [m]. expansion : α_sh [1/K].
    shaft_temperature, reference_temperature : T_shaft, T_ref [K or °C, same unit].
    """
    return float(expansion) * float(radius) * (float(shaft_temperature) - float(reference_temperature))


@dataclass(frozen=True)
class ThermalDistortion:
    """Thermal displacement of the pad with the tilt removed.

    Attributes
    ----------
    displacement : (n_nodes, 3) nodal displacement [m] (pad frame).
    radial_film : (n_film_nodes,) outward radial film-face displacement [m], film-node order: the
        term u_r^th added to h.
    tilt_removed : the tilt angle taken out by the projection [rad] (diagnostic; depends on the
        temporary constraint, not physical).
    """

    displacement: np.ndarray
    radial_film: np.ndarray
    tilt_removed: float


class PadThermalModel:
    """Factorised thermo-elastic pad model.

    Parameters
    ----------
    mesh : pad mesh.
    youngs_modulus [Pa], poisson_ratio [-], expansion α_p [1/K] : pad material.
    reference_temperature : T_ref [same unit as the temperatures passed to :meth:`solve`].
    density : only scales M in the tilt projection, which it does not affect (uniform pad).
    recycle_rtol : relative residual accepted by :meth:`radial_film_many`'s projection on earlier
        solutions (:class:`tpjb.pad.linalg.RecyclingSolver`); 0 = every solve direct. On the paper
        bearing's ETHD loop the film-face error of a projected solve is about 0.4 × residual ×
        |u_r|, below 1 nm at 1e-3 (measured; ``tests/pad/test_thermal_recycling.py`` checks the
        projection).
    """

    def __init__(self, mesh: PadMesh, youngs_modulus: float, poisson_ratio: float,
                 expansion: float, reference_temperature: float, density: float = 1.0,
                 recycle_rtol: float = 1e-3) -> None:
        self.mesh = mesh
        self.E, self.nu, self.alpha = float(youngs_modulus), float(poisson_ratio), float(expansion)
        self.T_ref = float(reference_temperature)
        self._density = float(density)
        asm = hex20.VectorAssembler(mesh.conn, mesh.n_nodes, 3)
        K = asm.matrix(hex20.elastic_stiffness(mesh.coords, mesh.conn, youngs_modulus, poisson_ratio))
        self.K = K
        self._M = None
        # temporary constraint against the tilt: the strip rotation δ for a pivot strip, else u_x'
        # at the back-face leading-edge node nearest the mid-plane (|y'| large there, and the tilt
        # moves it along x')
        red = Reduction(mesh)
        if red.delta is not None:
            drop = red.delta
        else:
            g = mesh.grid_index
            col = g[0, :, -1]
            col = col[col >= 0]
            extra = int(col[np.argmin(np.abs(mesh.coords[col, 2]))])
            drop = int(np.searchsorted(red.selected, 3 * extra))
        keep = np.setdiff1d(np.arange(red.n_r), [drop])
        self._T = red.T[:, keep]
        self.reduced_stiffness = sp.csr_matrix(self._T.T @ K @ self._T)
        self._order = np.searchsorted(keep, red.perm[red.perm != drop])
        self._shared: dict[str, SparseFactor] = {}       # the factorisation, shared by fresh() views
        self._recycle = (float(recycle_rtol), None)       # (rtol, max_basis) of the recycler
        self._recycler: RecyclingSolver | None = None
        lam, mu = hex20.lame(youngs_modulus, poisson_ratio)
        Ce = hex20.thermal_coupling(mesh.coords, mesh.conn)          # (n_el, 60, 20)
        dconn = hex20.dof_connectivity(mesh.conn)
        rows = np.repeat(dconn, 20, axis=1).ravel()
        cols = np.tile(mesh.conn, (1, 60)).ravel()
        self._C = sp.csr_matrix(((3 * lam + 2 * mu) * self.alpha * Ce.ravel(), (rows, cols)),
                                shape=(3 * mesh.n_nodes, mesh.n_nodes))   # f_th = C (T − T_ref)
        t = mesh.tilt_field().ravel()
        self._t = t
        # M t from the scalar (node) mass matrix: M = Ms ⊗ I₃, no 60 × 60 element masses needed
        Ms = Assembler(mesh.conn, mesh.n_nodes).matrix(
            hex20.scalar_mass(mesh.coords, mesh.conn, self._density))
        self._Mt = (Ms @ t.reshape(-1, 3)).ravel()
        self._tMt = float(t @ self._Mt)

    @property
    def _factor(self) -> SparseFactor:
        """Factorisation of the reduced stiffness (built on first solve, ~4-6 s on the paper mesh;
        :mod:`tpjb.pad.influence` builds the influence map without it)."""
        if "K" not in self._shared:
            self._shared["K"] = SparseFactor(self.reduced_stiffness.tocsc(), self._order)
        return self._shared["K"]

    @property
    def recycler(self) -> RecyclingSolver:
        """The warm-start solver of :meth:`radial_film_many` (made on first use)."""
        if self._recycler is None:
            rtol, max_basis = self._recycle
            kw = {} if max_basis is None else {"max_basis": max_basis}
            self._recycler = RecyclingSolver(self._factor, rtol=rtol, **kw)
        return self._recycler

    @property
    def reduction(self) -> sp.csr_matrix:
        """u = T r: (3 n_nodes, n_r) map from the reduced unknowns of :attr:`reduced_stiffness` (a
        selection of the unconstrained displacement unknowns, the temporary tilt constraint removed)."""
        return self._T

    @property
    def thermal_load(self) -> sp.csr_matrix:
        """C: (3 n_nodes, n_nodes), f_th = C (T − T_ref) [N/K]."""
        return self._C

    def tilt_projection(self) -> tuple[np.ndarray, np.ndarray]:
        """(t, M t / tᵀM t): the rigid tilt field and the weights of its removal u ← u − t (w·u)."""
        return self._t, self._Mt / self._tMt

    @property
    def M(self) -> sp.csr_matrix:
        """Consistent mass matrix (3 n_nodes)² [kg] (assembled on first use; diagnostics only)."""
        if self._M is None:
            self._M = elasticity_matrices(self.mesh, self.E, self.nu, self._density)[1]
        return self._M

    def load(self, temperature: np.ndarray) -> np.ndarray:
        """Thermal load vector f_th (3 n_nodes,) [N] for nodal temperatures (n_nodes,)."""
        return self._C @ (np.asarray(temperature, dtype=float) - self.T_ref)

    def solve(self, temperature: np.ndarray | float) -> ThermalDistortion:
        """Thermal distortion for a nodal temperature field (n_nodes,) or a uniform temperature."""
        T = np.broadcast_to(np.asarray(temperature, dtype=float), (self.mesh.n_nodes,))
        f = self.load(T)
        u = self._T @ self._factor.solve(self._T.T @ f)
        c = float(self._Mt @ u) / self._tMt
        u -= c * self._t
        return ThermalDistortion(displacement=u.reshape(-1, 3), radial_film=film_radial(self.mesh, u),
                                 tilt_removed=c)

    def forget(self) -> None:
        """Forget earlier solutions (so that a solve does not depend on the ones before it)."""
        if self._recycler is not None:
            self._recycler.forget()

    def fresh(self) -> PadThermalModel:
        """The same factorised model with its own, empty warm-start history (the shared model is
        not changed: one operating point's solves then depend on nothing solved before it)."""
        view = copy.copy(self)
        if self._recycler is not None:
            view._recycle = (self._recycler.rtol, self._recycler.max_basis)
        view._recycler = None
        return view

    def radial_film_many(self, temperatures: np.ndarray) -> np.ndarray:
        """Film-face radial distortion (k, n_film) for k nodal temperature fields (k, n_nodes).

        One factorised solve with k right-hand sides (the pads of a bearing), about as costly as a
        single one: the triangular factors are traversed once; or, when the loads are close enough
        to earlier ones, their Galerkin projection on the earlier solutions (``recycle_rtol``).
        Call :meth:`forget` to start a new sequence (a new operating point).
        """
        dT = np.atleast_2d(np.asarray(temperatures, dtype=float)) - self.T_ref
        return self._radial(dT, self.recycler.solve)

    def radial_film_increments(self, increments: np.ndarray) -> np.ndarray:
        """Film-face radial distortion (k, n_film) of k nodal temperature rises above T_ref
        (k, n_nodes): the linear map itself, solved directly (no recycling)."""
        return self._radial(np.atleast_2d(np.asarray(increments, dtype=float)), self._factor.solve)

    def _radial(self, dT: np.ndarray, solve) -> np.ndarray:
        f = self._C @ dT.T                                            # (3 n_nodes, k)
        u = self._T @ solve(np.asarray(self._T.T @ f))
        c = (self._Mt @ u) / self._tMt                                # (k,)
        u -= self._t[:, None] * c[None, :]
        return film_radial(self.mesh, u).T

    def distortion_map(self) -> DistortionMap:
        """The film-face radial distortion as an explicit (n_film, n_nodes) matrix of the nodal
        temperature rise, u_r = D (T − T_ref), by the adjoint: with F the film-face radial component
        and Π = I − t wᵀ the tilt removal, D = F Π T K_r⁻¹ Tᵀ C, so Dᵀ = Cᵀ T K_r⁻¹ (F Π T)ᵀ — one
        back-substitution of n_film right-hand sides (K_r is symmetric), exact to round-off."""
        m = self.mesh
        e = m.film_radial_directions()                                # (n_film, 3)
        n_film = len(m.film_to_pad)
        rows = (3 * np.asarray(m.film_to_pad)[:, None] + np.arange(3)).ravel()
        F = sp.csr_matrix((e.ravel(), (np.repeat(np.arange(n_film), 3), rows)),
                          shape=(n_film, 3 * m.n_nodes))
        w = self._Mt / self._tMt
        Ft = F @ self._t                                              # (n_film,) F t
        rhs = (self._T.T @ F.T).toarray() - np.outer(self._T.T @ w, Ft)   # (F Π T)ᵀ, (n_r, n_film)
        Y = self._factor.solve(rhs)
        D = np.asarray((self._C.T @ (self._T @ Y)).T)                 # (n_film, n_nodes) [m/K]
        return DistortionMap(np.ascontiguousarray(D), self.T_ref)


@dataclass(frozen=True)
class DistortionMap:
    """A pad's film-face thermal distortion (tilt removed) as an explicit linear map of its nodal
    temperatures (:meth:`PadThermalModel.distortion_map`): applying it is one dense product and needs
    no elastic factorisation, so it can be kept in the user cache (:mod:`tpjb.cache`).

    Attributes
    ----------
    matrix : (n_film, n_nodes) D [m/K], u_r = D (T − T_ref). reference_temperature : T_ref.
    """

    matrix: np.ndarray
    reference_temperature: float

    def radial_film_many(self, temperatures: np.ndarray) -> np.ndarray:
        """Film-face radial distortion (k, n_film) [m] for k nodal temperature fields (k, n_nodes)
        (as :meth:`PadThermalModel.radial_film_many`)."""
        dT = np.atleast_2d(np.asarray(temperatures, dtype=float)) - self.reference_temperature
        return dT @ self.matrix.T

    def to_npy(self, path) -> None:
        """Write the matrix to an uncompressed ``.npy`` file (T_ref is applied by the reader)."""
        with open(path, "wb") as f:
            np.save(f, self.matrix)

    @classmethod
    def from_npy(cls, path, reference_temperature: float, shape: tuple[int, int]) -> DistortionMap:
        """Read a matrix written by :meth:`to_npy`, memory-mapped; raises unless it has ``shape``."""
        D = np.load(path, mmap_mode="r", allow_pickle=False)
        if D.shape != tuple(shape) or D.dtype != np.float64:
            raise ValueError(f"distortion map of shape {D.shape} ({D.dtype}), expected {tuple(shape)}")
        return cls(D, float(reference_temperature))


@dataclass(frozen=True)
class PadThermalState:
    """Conduction and distortion of every pad of a bearing (ETHD, paper §2.4).

    Attributes
    ----------
    radial_film : (P, n_film_nodes) outward radial film-face thermal displacement per pad [m], the
        u_r^th term of h (without the shaft growth).
    heat_from_film : (P,) heat conducted from the film into each full pad [W].
    pad_max_temperature : (P,) maximum pad temperature [input unit].
    temperatures : list of P :class:`~tpjb.pad.conduction.PadTemperature`.
    """

    radial_film: np.ndarray
    heat_from_film: np.ndarray
    pad_max_temperature: np.ndarray
    temperatures: list


@dataclass(frozen=True)
class ThermalInfluence:
    """The pad's film-face thermal distortion as an explicit linear map of its boundary data.

    Conduction and distortion are linear, so for the paper's face conditions (film temperature on
    the film face, mixing temperature on the leading face, supply temperature on the back; Robin
    faces at one ambient temperature)

        u_r = S T_film + s_lead T_lead + s_back T_back + s_amb T_amb − g T_ref,

    with g the distortion of a uniform unit rise (free expansion). Built by one bordered sparse
    factorisation of both models (:meth:`PadThermoElastic.influence`, :mod:`tpjb.pad.influence`;
    exact to round-off); applying it costs one
    dense (n × n) product per pad and no elastic factorisation, so the pipeline computes it once per
    bearing and every grid point reads it (``thermal_influence`` of :func:`tpjb.bearing.solve.solve_point`).

    Attributes
    ----------
    film : (n, n) S [m/K], n film nodes. leading, back, ambient, uniform : (n,) [m/K] (zeros when that
    face is not of that kind). reference_temperature : T_ref. fingerprint : the pad model it belongs to
    (:meth:`PadThermoElastic.fingerprint`).
    """

    film: np.ndarray
    leading: np.ndarray
    back: np.ndarray
    ambient: np.ndarray
    uniform: np.ndarray
    reference_temperature: float
    fingerprint: str

    def radial(self, film_temperature: np.ndarray, leading_temperature: np.ndarray,
               back_temperature: float, ambient_temperature: float) -> np.ndarray:
        """Film-face radial distortion (P, n) [m] for film temperatures (P, n) and leading-edge
        temperatures (P,)."""
        Tf = np.atleast_2d(np.asarray(film_temperature, dtype=float))
        Tl = np.broadcast_to(np.asarray(leading_temperature, dtype=float), (Tf.shape[0],))
        const = (float(back_temperature) * self.back + float(ambient_temperature) * self.ambient
                 - self.reference_temperature * self.uniform)
        return Tf @ self.film.T + Tl[:, None] * self.leading[None, :] + const[None, :]


def own_history(history: dict[str, PadThermalModel] | None, key: str,
                model: PadThermalModel) -> PadThermalModel:
    """``model`` itself for a cached model (``history`` None), else the view's own
    :meth:`PadThermalModel.fresh` copy of it, made on first use and kept in ``history[key]``."""
    if history is None:
        return model
    if key not in history:
        history[key] = model.fresh()
    return history[key]


class PadThermoElastic:
    """Pad conduction followed by thermal distortion, both factorised once (reused for all pads of
    a bearing, which are identical, and across THD iterations).

    Parameters
    ----------
    mesh : pad mesh (:func:`tpjb.mesh.pad.build_pad_mesh` on the bearing's film mesh).
    conductivity : k_p [W/(m K)]. youngs_modulus [Pa], poisson_ratio [-], expansion α_p [1/K].
    reference_temperature : T_ref at which the clearances hold (recommended: T_supply).
    robin : optional face → h [W/(m² K)] for convective faces (the Dirichlet faces are then the
        paper's minus those listed here); ambient temperatures are passed to :meth:`solve`.

    The distortion model (the elastic factorisation, ~7 s on the paper mesh) is built on first use;
    with a :class:`ThermalInfluence` set (:meth:`use_influence`, or a view from :meth:`for_point`)
    :meth:`solve` never needs it. The factorisations are built once and shared by the views of
    :meth:`for_point`, each of which has its own influence map and warm-start history.
    """

    def __init__(self, mesh: PadMesh, conductivity: float, youngs_modulus: float,
                 poisson_ratio: float, expansion: float, reference_temperature: float,
                 robin: dict[str, float] | None = None) -> None:
        robin = dict(robin or {})
        self.mesh = mesh
        # Dirichlet faces in PadConduction's default priority order (film, back, leading)
        self._faces = (tuple(f for f in ("film", "back", "leading") if f not in robin), robin)
        self._built: dict[str, object] = {}       # factorisations, built on first use, shared by views
        self._history: dict[str, PadThermalModel] | None = None    # a view's own warm-start models
        self._material = (float(conductivity), float(youngs_modulus), float(poisson_ratio),
                          float(expansion))
        self.T_ref = float(reference_temperature)
        self.influence_map: ThermalInfluence | None = None

    @property
    def conduction(self):
        """The pad's factorised :class:`~tpjb.pad.conduction.PadConduction` with the paper's faces
        (built on first use: the cross-film model solves its own pad's conduction)."""
        if "conduction" not in self._built:
            from tpjb.pad.conduction import PadConduction

            dirichlet, robin = self._faces
            self._built["conduction"] = PadConduction(self.mesh, self._material[0], dirichlet=dirichlet,
                                                      robin=robin)
        return self._built["conduction"]

    @property
    def distortion(self) -> PadThermalModel:
        """The factorised thermo-elastic pad model (built on first use; a view's has its own
        warm-start history)."""
        if "distortion" not in self._built:
            _, E, nu, alpha = self._material
            self._built["distortion"] = PadThermalModel(self.mesh, E, nu, alpha, self.T_ref)
        return own_history(self._history, "distortion", self._built["distortion"])

    @property
    def has_distortion(self) -> bool:
        return "distortion" in self._built

    def for_point(self, influence: ThermalInfluence | None) -> PadThermoElastic:
        """A view for one operating point: the same factorisations (built once, shared), the
        film-face distortion from ``influence`` (checked; None: from the factorised model) and a
        warm-start history of its own. The model itself is not changed."""
        self._check_influence(influence)
        view = copy.copy(self)
        view.influence_map = influence
        view._history = {}
        return view

    def fingerprint(self) -> str:
        """Identifies the model an influence map was built for (mesh, material, faces, T_ref)."""
        import hashlib
        import json

        m = self.mesh
        key = {"n_nodes": int(m.n_nodes), "n_film": int(len(m.film_to_pad)),
               "coords": float(np.round(np.abs(m.coords).sum(), 9)), "material": self._material,
               "T_ref": self.T_ref, "dirichlet": list(self._faces[0]),
               "robin": sorted(self._faces[1].items())}
        return hashlib.sha1(json.dumps(key, sort_keys=True).encode()).hexdigest()[:16]

    def influence(self) -> ThermalInfluence:
        """The exact :class:`ThermalInfluence` of this pad, from one bordered sparse factorisation of
        conduction and distortion together (:mod:`tpjb.pad.influence`; ~17 s CPU on the paper mesh,
        no factorisation of either model is needed or kept)."""
        from tpjb.pad.influence import bordered_system, influence_arrays

        # a distortion model made here is dropped once its matrices are in the system (~0.4 GB)
        system = bordered_system(self.conduction, self._built.get("distortion")
                                 or PadThermalModel(self.mesh, *self._material[1:], self.T_ref))
        arrays = influence_arrays(system)
        return ThermalInfluence(**arrays, reference_temperature=self.T_ref, fingerprint=self.fingerprint())

    def use_influence(self, influence: ThermalInfluence | None) -> None:
        """Take the film-face distortion from ``influence`` (None: from the factorised model); the
        solver uses :meth:`for_point` views instead, which leave this model unchanged."""
        self._check_influence(influence)
        self.influence_map = influence

    def _check_influence(self, influence: ThermalInfluence | None) -> None:
        if influence is not None:
            n = len(self.mesh.film_to_pad)
            if influence.film.shape != (n, n) or influence.fingerprint != self.fingerprint():
                raise ValueError(
                    f"thermal_influence: built for another pad model (fingerprint "
                    f"{influence.fingerprint}, shape {influence.film.shape}; this pad: "
                    f"{self.fingerprint()}, ({n}, {n})); rebuild it for this bearing and mesh")

    def solve(self, film_temperature: np.ndarray, leading_temperature: np.ndarray,
              supply_temperature: float, ambient: dict[str, float] | None = None,
              outputs: bool = True) -> PadThermalState:
        """Temperatures and distortions of P pads.

        Parameters
        ----------
        film_temperature : (P, n_film_nodes) film nodal temperature per pad (or (n_film_nodes,)).
        leading_temperature : (P,) mixing temperature at each pad's leading edge (or a scalar).
        supply_temperature : T_s on the pad backs.
        ambient : Robin face → T_∞ (same for all pads).
        outputs : False = only the distortion is needed (inside the THD loop): with an influence
            map the pad conduction is then not solved, and ``heat_from_film`` and
            ``pad_max_temperature`` are NaN, ``temperatures`` empty.
        """
        Tf = np.atleast_2d(np.asarray(film_temperature, dtype=float))
        n_pads = Tf.shape[0]
        Tl = np.broadcast_to(np.asarray(leading_temperature, dtype=float), (n_pads,))
        amb = sorted(set((ambient or {}).values()))
        radial = None                 # the map holds for one ambient temperature
        if self.influence_map is not None and len(amb) <= 1:
            radial = self.influence_map.radial(Tf, Tl, supply_temperature, amb[0] if amb else 0.0)
            if not outputs:
                nan = np.full(n_pads, np.nan)
                return PadThermalState(radial_film=radial, heat_from_film=nan,
                                       pad_max_temperature=nan, temperatures=[])
        dirichlet = self.conduction.dirichlet
        # all pads in one multi-right-hand-side back-substitution of the shared factorisation
        temps = self.conduction.solve_many(
            film=Tf, leading=Tl if "leading" in dirichlet else None,
            back=supply_temperature if "back" in dirichlet else None, ambient=ambient)
        if radial is None:
            radial = self.distortion.radial_film_many(np.stack([t.temperature for t in temps]))
        return PadThermalState(radial_film=radial,
                               heat_from_film=np.array([t.heat_from_film_full for t in temps]),
                               pad_max_temperature=np.array([t.temperature.max() for t in temps]),
                               temperatures=temps)
