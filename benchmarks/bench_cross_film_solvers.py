"""Linear solvers for the coupled cross-film film–pad systems of one ETHD point (docs/theory/energy.md §11).

Two steps:

``capture``: one cross-film ETHD solve on the paper mesh (9000 rpm / 40 bar by default) with a hook on
:func:`tpjb.film.cross_film_system.unit_responses` that saves, for the pads of one mid-loop
outer iteration, the free block ``K_ff`` (its unknowns in the production elimination order), the
unit right-hand sides, the previous outer iteration's solutions (warm starts) and the structure
(film nodes, levels, pad unknowns, in-plane node coordinates) to ``/tmp/xfilm-<call>.npz``; the
solve is stopped once they are saved.

``compare``: on those systems, CPU time (setup, solve of the four loads), iterations and the max
abs error [K] against the direct solution of the direct factorisation and of the Krylov variants.

    python benchmarks/bench_cross_film_solvers.py capture
    python benchmarks/bench_cross_film_solvers.py compare

One core: ``OPENBLAS_NUM_THREADS=1`` is set before numpy is imported.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse  # noqa: E402
import glob  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402
from dataclasses import replace  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import scipy.sparse as sp  # noqa: E402
import scipy.sparse.linalg as spla  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
BEARING = ROOT / "config/bearings/cerda-varela-santos-2012.yaml"


class _Captured(Exception):
    pass


def capture(args) -> None:
    from tpjb.bearing.solve import solve_point
    from tpjb.config import load_bearing
    from tpjb.film import energy3d
    from tpjb.film.mixing import StarvationWarning

    bearing = load_bearing(BEARING)
    bearing = replace(bearing, thermal=replace(bearing.thermal, film_walls="cross_film"))
    n_pads = bearing.pads.count
    first = args.iteration * n_pads
    orig, orig_init = energy3d.unit_responses, energy3d.CrossFilmEnergy.__init__
    calls, current = [0], {}

    def init(self, *a, **kw):             # the problem whose unit loads are being solved
        current["e"] = self
        orig_init(self, *a, **kw)

    def hook(Kff, rhs, pattern, factorise, previous, **kw):
        k = calls[0]
        calls[0] += 1
        out = orig(Kff, rhs, pattern, factorise, previous, **kw)
        if first <= k < first + n_pads:
            e = current["e"]
            x0 = {f"x0_{key}": (previous[key] if previous is not None else np.zeros_like(b))
                  for key, b in rhs.items()}
            Kc = sp.csr_matrix(Kff)           # free unknowns already in the elimination order
            np.savez(f"/tmp/xfilm-{k - first}.npz", data=Kc.data, indices=Kc.indices,
                     indptr=Kc.indptr, shape=Kc.shape, free=pattern.free, n_nodes=e.mesh.n_nodes,
                     M=e.M, n_dof=e.n_dof, nodes=e.mesh.nodes, U=e.U,
                     injected=e.injection is not None,
                     perm=np.arange(Kc.shape[0]) if pattern.gmap is not None else -1,
                     **{f"b_{key}": b for key, b in rhs.items()}, **x0,
                     **{f"x_{key}": out[key] for key in rhs})
            print(f"saved pad call {k} (pad {k - first}), n = {Kc.shape[0]}, nnz = {Kc.nnz}, "
                  f"injection: {e.injection is not None}", flush=True)
            if k == first + n_pads - 1:
                raise _Captured
        return out

    energy3d.CrossFilmEnergy.__init__ = init
    energy3d.unit_responses = hook
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StarvationWarning)
        try:
            solve_point(bearing, speed_rpm=args.rpm, load_n=1918.0, p_inj_bar=args.bar, physics="ethd",
                        modes_per_pad=2)
        except _Captured:
            print("captured")


def _keys(d: dict) -> list[str]:
    """The unit loads saved in a captured system (``f``, ``leading``[, ``other``], ``journal``)."""
    return [k[2:] for k in d if k.startswith("b_")]


def _load(path: str) -> dict:
    z = np.load(path)
    d = {k: z[k] for k in z.files}
    d["A"] = sp.csr_matrix((d["data"], d["indices"], d["indptr"]), shape=tuple(d["shape"]))
    return d


def _orderings(d: dict) -> dict[str, np.ndarray]:
    """Permutations of the free unknowns: natural, reverse Cuthill–McKee, cross-film index fastest
    (each film column contiguous), downwind (the columns in the journal's direction of motion, the
    pad's unknowns last) and the production nested dissection."""
    free, n, n_dof = d["free"], int(d["n_nodes"]), int(d["n_dof"])
    film = free < n_dof
    node = np.where(film, free % n, n + free - n_dof)    # pad unknowns after every film node
    level = np.where(film, free // n, 0)
    y = np.concatenate([d["nodes"][:, 0], np.full(free.size, np.inf)])
    z = np.concatenate([d["nodes"][:, 1], np.zeros(free.size)])
    out = {"natural": np.arange(free.size),
           "rcm": np.asarray(sp.csgraph.reverse_cuthill_mckee(d["A"], symmetric_mode=True)),
           "column": np.lexsort((level, node)),
           "downwind": np.lexsort((level, node, z[node], np.sign(d["U"]) * y[node]))}
    if d["perm"].ndim and d["perm"].size == free.size:
        out["nd"] = d["perm"]
    return out


def _gmres(A, b, M, x0, rtol, maxiter):
    its = [0]

    def count(_r):
        its[0] += 1

    x, info = spla.gmres(A, b, x0=x0, M=M, rtol=rtol, atol=0.0, restart=maxiter, maxiter=1,
                         callback=count, callback_type="pr_norm")
    return x, its[0], info


def _run(d, name, setup, rtol=1e-10, maxiter=80, warm=True):
    """Time the setup and the four solves; errors against the direct solutions ``d["ref_*"]``
    (the unit loads' responses scaled by 60 K, a typical inlet/journal temperature). A setup
    returning a tuple is a direct solver (its solve) or, with a second item, an approximate solver
    used for iterative refinement in double precision; else a GMRES preconditioner."""
    A = d["A"]
    t0 = time.process_time()
    prec = setup(A)
    t1 = time.process_time()
    its, err, fails = [], 0.0, 0
    for key in _keys(d):
        b = d[f"b_{key}"]
        if prec is None:
            continue
        if not np.any(b):
            continue
        if isinstance(prec, tuple) and len(prec) == 1:          # a direct solver
            x, it = prec[0](b), 0
        elif isinstance(prec, tuple):                            # iterative refinement
            x = np.zeros_like(b) if not warm else d[f"x0_{key}"].copy()
            it, r = 0, b - A @ x
            while it < maxiter and np.linalg.norm(r) > rtol * np.linalg.norm(b):
                x += prec[0](r)
                it, r = it + 1, b - A @ x
            fails += np.linalg.norm(A @ x - b) > rtol * np.linalg.norm(b)
        else:
            x, it, info = _gmres(A, b, prec, d[f"x0_{key}"] if warm else None, rtol, maxiter)
            fails += info != 0 or (np.linalg.norm(A @ x - b) > 10 * rtol * np.linalg.norm(b))
        its.append(it)
        err = max(err, float(np.max(np.abs(x - d[f"ref_{key}"]))) * (60.0 if key != "f" else 1.0))
    t2 = time.process_time()
    print(f"{name:42s} {t1 - t0:8.3f} {t2 - t1:8.3f} {str(its):>18s} {err:10.2e} "
          f"{'' if not fails else 'NOT CONVERGED'}", flush=True)


def _ilu(perm, drop, fill):
    def setup(A):
        Ap = sp.csc_matrix(A[perm][:, perm])
        ilu = spla.spilu(Ap, drop_tol=drop, fill_factor=fill, permc_spec="NATURAL",
                         diag_pivot_thresh=0.0)

        def mv(r):
            x = np.empty_like(r)
            x[perm] = ilu.solve(r[perm])
            return x
        return spla.LinearOperator(A.shape, matvec=mv, dtype=float)
    return setup


def _block_gs(d, perm_film, drop, fill):
    """Block Gauss–Seidel: film levels (ILU in ``perm_film`` order) then the pad's other nodes
    (exact LU: that block is the pad's constant conduction matrix, factorised once per bearing;
    its setup time is printed apart)."""
    film = d["free"] < int(d["n_dof"])
    fi, pi = np.flatnonzero(film), np.flatnonzero(~film)

    def setup(A):
        A = sp.csr_matrix(A)
        F = A[fi][:, fi]
        D, P = A[pi][:, fi], A[pi][:, pi]
        t0 = time.process_time()
        lp = spla.splu(sp.csc_matrix(P), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                       options=dict(SymmetricMode=True))
        print(f"    (pad block LU, once per bearing: {time.process_time() - t0:.3f} s)")



        sub = np.searchsorted(fi, perm_film[film[perm_film]])      # film positions in the order
        ilu = spla.spilu(sp.csc_matrix(F[sub][:, sub]), drop_tol=drop, fill_factor=fill,
                         permc_spec="NATURAL", diag_pivot_thresh=0.0)

        def mv(r):
            x = np.empty_like(r)
            xf = np.empty(fi.size)
            xf[sub] = ilu.solve(r[fi][sub])
            x[fi] = xf
            x[pi] = lp.solve(r[pi] - D @ xf)
            return x
        return spla.LinearOperator(A.shape, matvec=mv, dtype=float)
    return setup


def _line_gs(d, order):
    """Line Gauss–Seidel in the downwind order as the preconditioner: the film's block lower
    triangle (each cross-film column a diagonal block, the columns in ``order``; LU of a block
    triangular matrix fills only those blocks) followed by the exact solve of the pad's other
    nodes (its constant conduction block, factorised once per bearing; time printed apart)."""
    free, n, n_dof = d["free"], int(d["n_nodes"]), int(d["n_dof"])
    film = free < n_dof
    fi, pi = np.flatnonzero(film), np.flatnonzero(~film)
    rank = np.empty(free.size, dtype=np.int64)
    rank[order] = np.arange(free.size)

    def setup(A):
        A = sp.csr_matrix(A)
        P, D = A[pi][:, pi], A[pi][:, fi]
        t0 = time.process_time()
        lp = spla.splu(sp.csc_matrix(P), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                       options=dict(SymmetricMode=True))
        print(f"    (pad block LU, once per bearing: {time.process_time() - t0:.3f} s)")
        t0 = time.process_time()
        sub = fi[np.argsort(rank[fi])]                 # film unknowns in the order
        F = sp.coo_matrix(A[sub][:, sub])
        node = free[sub] % n
        keep = (F.col <= F.row) | (node[F.col] == node[F.row])
        L = sp.csc_matrix((F.data[keep], (F.row[keep], F.col[keep])), shape=F.shape)
        lf = spla.splu(L, permc_spec="NATURAL", diag_pivot_thresh=0.0, options=dict(SymmetricMode=True))
        pos = np.searchsorted(fi, sub)

        def mv(r):
            x = np.empty_like(r)
            xf = np.empty(fi.size)
            xf[pos] = lf.solve(r[sub])
            x[fi] = xf
            x[pi] = lp.solve(r[pi] - D @ xf)
            return x
        print(f"    (film block triangle LU: {time.process_time() - t0:.3f} s, "
              f"{lf.L.nnz + lf.U.nnz} entries)")
        return spla.LinearOperator(A.shape, matvec=mv, dtype=float)
    return setup


def _single(perm, refine=False):
    """Single-precision LU (same order) as GMRES's preconditioner or for iterative refinement in
    double precision (``refine``)."""
    def setup(A):
        lu = spla.splu(sp.csc_matrix(A[perm][:, perm], dtype=np.float32), permc_spec="NATURAL",
                       diag_pivot_thresh=0.1, options=dict(SymmetricMode=True))

        def mv(r):
            x = np.empty_like(r)
            x[perm] = lu.solve(r[perm].astype(np.float32))
            return x
        return (mv, "refine") if refine else spla.LinearOperator(A.shape, matvec=mv, dtype=float)
    return setup


def _direct(perm, spec="NATURAL"):
    def setup(A):
        if perm is None:
            lu = spla.splu(sp.csc_matrix(A), permc_spec=spec, diag_pivot_thresh=0.1,
                           options=dict(SymmetricMode=True))
            return (lu.solve,)
        lu = spla.splu(sp.csc_matrix(A[perm][:, perm]), permc_spec="NATURAL", diag_pivot_thresh=0.1,
                       options=dict(SymmetricMode=True))

        def solve(b):
            x = np.empty_like(b)
            x[perm] = lu.solve(b[perm])
            return x
        return (solve,)
    return setup


def compare(args) -> None:
    files = sorted(glob.glob(args.files))
    if not files:
        raise SystemExit(f"no captured systems match {args.files}: run the capture step first")
    for path in files[: args.max_files]:
        d = _load(path)
        # the solutions are stored from the production path; re-solve directly for the reference
        A = d["A"]
        print(f"\n{path}: n = {A.shape[0]}, nnz = {A.nnz}, injection: {bool(d['injected'])}; "
              "error: max abs over the loads, the unit loads scaled by 60 K")
        print(f"{'variant':42s} {'setup s':>8s} {'solve s':>8s} {'iterations':>18s} {'max err K':>10s}")
        orders = _orderings(d)
        nd = orders.get("nd")
        solve = _direct(nd)(A)[0]
        for key in _keys(d):
            d[f"ref_{key}"] = solve(d[f"b_{key}"])
        if nd is not None:
            _run(d, "direct SuperLU, nested dissection", _direct(nd))
            _run(d, "single-precision LU (nd) + refinement", _single(nd, True), rtol=1e-12, warm=False)
            _run(d, "single-precision LU (nd) + GMRES", _single(nd), rtol=1e-12)
        _run(d, "line GS downwind + pad LU, GMRES", _line_gs(d, orders["downwind"]))
        for oname in args.orderings.split(","):
            for drop in (float(v) for v in args.drops.split(",")):
                for fill in (float(v) for v in args.fills.split(",")):
                    _run(d, f"ILU {oname} drop {drop:g} fill {fill:g} GMRES",
                         _ilu(orders[oname], drop, fill))
        for drop in (float(v) for v in args.block_drops.split(",") if v):
            _run(d, f"block GS film ILU {drop:g} + pad LU", _block_gs(d, orders["downwind"], drop, 10.0))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("step", choices=["capture", "compare"])
    ap.add_argument("--rpm", type=float, default=9000.0)
    ap.add_argument("--bar", type=float, default=40.0)
    ap.add_argument("--iteration", type=int, default=3, help="outer iteration captured (0-based)")
    ap.add_argument("--files", default="/tmp/xfilm-*.npz")
    ap.add_argument("--max-files", type=int, default=5)
    ap.add_argument("--orderings", default="rcm,downwind", help="of natural,rcm,column,downwind,nd")
    ap.add_argument("--drops", default="1e-3,1e-4")
    ap.add_argument("--fills", default="10")
    ap.add_argument("--block-drops", default="", help="film ILU drop tolerances of the block GS")
    args = ap.parse_args()
    if args.step == "capture":
        capture(args)
    else:
        compare(args)


if __name__ == "__main__":
    main()
