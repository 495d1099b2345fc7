"""Flows across the film's edges for the averaged energy equation (docs/theory/energy.md §3–4).

The flow per unit width q = (Uh/2 − h³/(12μ) ∂p/∂ȳ, −h³/(12μ) ∂p/∂z̄) [m²/s] on the boundary edges
splits into the part leaving and the part entering; the entering oil carries the inflow
temperature. On the circumferential edges the entering part may be the forward stream of the
Couette–Poiseuille profile (two streams, :func:`couette_poiseuille_forward`). This module holds
those edge streams, the inflow (Dirichlet) node sets of the strong condition, the weak inflow
matrix and the per-edge balances (:class:`BoundaryFlow`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tpjb.mesh.film import FilmMesh

#: width of the blend of ``two_stream="inflow"``: the entering stream q_in is capped at
#: max(−q·n, 0) / INFLOW_BLEND, i.e. two full streams where the net inflow is at least half of
#: q_in, falling linearly to the net flow alone as the net flow stops (session 4's value; with it
#: the grid's 40 bar T_max is smooth in speed, where the abrupt switch left 2–4 K bumps)
INFLOW_BLEND = 0.5

#: per boundary part, a list of (conn (e, 8), N (nq, 8), outflow·dl (e, nq), inflow·dl (e, nq))
EdgeStreams = dict[str, list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]]


@dataclass(frozen=True)
class BoundaryFlow:
    """Flow across one boundary part of the film (×area_factor).

    Attributes
    ----------
    outflow : ∫ max(q·n, 0) dl [m³/s] leaving the film.
    inflow : ∫ max(−q·n, 0) dl [m³/s] entering the film (positive).
    T_out_c : flux-weighted temperature of the outflow [°C] (NaN without outflow).
    T_in_c : flux-weighted temperature of the inflow [°C] (NaN without inflow).
    """

    outflow: float
    inflow: float
    T_out_c: float
    T_in_c: float

    @property
    def net_outflow(self) -> float:
        """outflow − inflow [m³/s]."""
        return self.outflow - self.inflow

    def heat_out(self, rho_cp: float, T_ref_c: float) -> float:
        """Net enthalpy flow leaving [W], relative to ``T_ref_c``."""
        out = self.outflow * (self.T_out_c - T_ref_c) if self.outflow > 0 else 0.0
        inn = self.inflow * (self.T_in_c - T_ref_c) if self.inflow > 0 else 0.0
        return rho_cp * (out - inn)


def couette_poiseuille_forward(U: float, G: np.ndarray) -> np.ndarray:
    """∫₀¹ max(u, 0) dξ of the film velocity u(ξ) = (1 − ξ)(U + G ξ) [m/s], ξ = x̄/h from the journal
    (U: journal speed; G = −h²/(2μ) ∂p/∂ȳ: the Poiseuille part). Its integral over the whole
    profile is U/2 + G/6 = q_ȳ/h; where U + Gξ changes sign inside (0, 1) the profile carries flow
    both ways and the forward part is integrated up to the root ξ0 = −U/G."""
    G = np.asarray(G, dtype=float)

    def F(a, b):                                   # ∫_a^b (1 − ξ)(U + Gξ) dξ
        def prim(x):
            return U * x + 0.5 * (G - U) * x**2 - G * x**3 / 3.0
        return prim(b) - prim(a)

    with np.errstate(divide="ignore", invalid="ignore"):
        x0 = np.where(G != 0.0, -U / np.where(G != 0.0, G, 1.0), -1.0)
    inside = (x0 > 0.0) & (x0 < 1.0)
    x0c = np.clip(x0, 0.0, 1.0)
    split = np.maximum(F(0.0, x0c), 0.0) + np.maximum(F(x0c, 1.0), 0.0)
    return np.where(inside, split, np.maximum(F(0.0, 1.0), 0.0))


def edge_streams(edges: dict, h: np.ndarray, p: np.ndarray, log_mu: np.ndarray, U: float,
                 two_stream: bool | str | None) -> EdgeStreams:
    """Outflow and inflow (× edge length weights) at the edge quadrature points of every part.

    Parameters
    ----------
    edges : the edge rules of :func:`tpjb.film.energy.geometry.edge_geometry`.
    h, p, log_mu : nodal film thickness [m], pressure [Pa] and ln μ [ln(Pa s)].
    U : journal surface speed [m/s].
    two_stream : the weak inflow's stream model on the circumferential edges (True, ``"inflow"``),
        or False/None for the net flow upwinded (and for the strong condition).
    """
    out: EdgeStreams = {}
    for name, lst in edges.items():
        out[name] = []
        for e in lst:
            conn, N, ax = e["conn"], e["N"], e["ax"]
            hq = h[conn] @ N.T
            gpn = (e["dNa"] @ p[conn][..., None])[..., 0]
            c = hq**3 / (12.0 * np.exp(log_mu[conn] @ N.T))
            qa = (0.5 * U * hq if ax == 0 else 0.0) - c * gpn
            qn = e["sign"] * qa
            if ax == 0 and two_stream:
                # two streams: the part of the velocity profile entering carries T_in even
                # where the net flow leaves (Couette inflow under a Poiseuille backflow)
                fwd = couette_poiseuille_forward(U, -6.0 * c * gpn / hq)
                q_in = hq * (fwd if e["sign"] < 0 else fwd - qa / hq)
                if two_stream == "inflow":
                    # one stream where the net flow leaves; the exchange fades continuously
                    # to it over the band where the net inflow is below half the entering
                    # stream, so the map T -> T_new does not jump as a stagnation point
                    # crosses a quadrature point (docs/theory/energy.md §4)
                    q_in = np.minimum(q_in, np.maximum(-qn, 0.0) / INFLOW_BLEND)
                q_out = q_in + qn
            else:
                q_in, q_out = np.maximum(-qn, 0.0), np.maximum(qn, 0.0)
            out[name].append((conn, N, np.maximum(q_out, 0.0) * e["dl"], np.maximum(q_in, 0.0) * e["dl"]))
    return out


def nodal_flux(mesh: FilmMesh, node_dNt: np.ndarray, node_count: np.ndarray, h: np.ndarray, p: np.ndarray,
               log_mu: np.ndarray, U: float) -> np.ndarray:
    """Nodal q (n, 2) [m²/s] from element gradients at the element's own nodes (averaged);
    ``node_dNt`` the stacked gradients (:func:`tpjb.film.energy.geometry.stacked_gradients`)."""
    gp = (node_dNt @ p[mesh.conn][..., None]).reshape(mesh.n_elements, -1, 2)
    gpn = np.stack([np.bincount(mesh.conn.ravel(), weights=gp[..., d].ravel(),
                                minlength=mesh.n_nodes) / node_count for d in range(2)], -1)
    c = h**3 / (12.0 * np.exp(log_mu))
    return np.column_stack([0.5 * U * h - c * gpn[:, 0], -c * gpn[:, 1]])


def inflow_nodes(mesh: FilmMesh, q_nodal: np.ndarray, h: np.ndarray, U: float, backflow_tolerance: float,
                 leading_hint: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """The strong condition's inflow nodes: (leading-edge nodes, other edges' nodes not on it).

    Leading edge: inflow, and weak backflow below ``backflow_tolerance`` × Uh/2 (a stagnation point
    on the edge has q → 0 and an ill-posed, wiggling temperature when left free); with
    ``leading_hint`` the tolerance applies only to the hinted nodes.
    """
    z0, z1 = mesh.z_lines[0], mesh.z_lines[-1]
    qn = q_nodal
    scale = 1e-9 * max(0.5 * abs(U) * h.max(), np.abs(qn).max(), 1e-300)
    weak = backflow_tolerance * 0.5 * abs(U) * h[mesh.leading]
    qle = qn[mesh.leading, 0]
    keep = qle > scale - weak
    if leading_hint is not None:
        keep = (qle > scale) | (keep & np.isin(mesh.leading, leading_hint))
    lead = mesh.leading[keep]
    trail = mesh.trailing[qn[mesh.trailing, 0] < -scale]
    z = mesh.nodes[mesh.side, 1]
    nz = np.where(z > 0.5 * (z0 + z1), 1.0, -1.0)
    side = mesh.side[qn[mesh.side, 1] * nz < -scale]
    leading = np.unique(lead)
    other = np.setdiff1d(np.unique(np.concatenate([trail, side])), leading)
    return leading, other


def weak_inflow(streams: EdgeStreams, edges: dict, rho_cp: float,
                n: int) -> tuple[list[tuple[np.ndarray, np.ndarray]], dict[str, np.ndarray]]:
    """Element matrices of the boundary term ∫ ρc_p q⁻ N_a N_b ds (q⁻ = max(−q·n, 0)) on all edges,
    as (element indices, (e, 8, 8)) pairs to add to the elements' own matrices (``edges`` the edge
    rules the ``streams`` were evaluated on), and the inflow load vectors ∫ ρc_p q⁻ N_a ds of the
    leading edge (``"leading"``) and of the other edges (``"other"``)."""
    loads = {"leading": np.zeros(n), "other": np.zeros(n)}
    blocks = []
    for name, lst in streams.items():
        key = "leading" if name == "leading" else "other"
        for (conn, N, _qp, qm), edge in zip(lst, edges[name], strict=True):
            blocks.append((edge["elems"], (rho_cp * qm @ edge["NN"]).reshape(-1, 8, 8)))
            loads[key] += np.bincount(conn.ravel(), weights=(rho_cp * qm @ N).ravel(), minlength=n)
    return blocks, loads


def edge_flow(streams: list, T: np.ndarray, area_factor: float, T_in: float | None = None) -> BoundaryFlow:
    """Flows across one boundary part; the inflow's temperature is ``T_in`` (weak inflow) or the
    nodal field ``T`` [°C]."""
    out = inn = hout = hin = 0.0
    for conn, N, qp, qm in streams:
        Tq = T[conn] @ N.T
        out += float(qp.sum())
        inn += float(qm.sum())
        hout += float(np.sum(qp * Tq))
        hin += float(np.sum(qm * (Tq if T_in is None else T_in)))
    return BoundaryFlow(outflow=area_factor * out, inflow=area_factor * inn,
                        T_out_c=hout / out if out > 0 else float("nan"),
                        T_in_c=hin / inn if inn > 0 else float("nan"))
