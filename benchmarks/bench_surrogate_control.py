"""Held-out error of the surrogate's control coefficients on a thermal grid (ETHD by default).

The paper's bearing on a coarse film mesh, solved with ``solve_point`` on a 5 × 5 speed × pressure
grid (3000–12000 rpm, 0–40 bar) and at 8 random held-out points inside it; each point's dataset
carries its result's own ``B_inj_full`` (the thermal result's control coefficients, at frozen
temperatures). The surrogate is fitted on the grid and validated on the held-out points
(:func:`tpjb.surrogate.validate`): the printed rows are those of ``{bearing}_validation.csv``.
CPU seconds (``time.process_time``) for the solves and the fit.

Run: ``python benchmarks/bench_surrogate_control.py [--physics ethd] [--modes-per-pad 2]
[--circumferential 20 --axial 6]``
"""

from __future__ import annotations

import argparse
import time
import warnings

import numpy as np

from tpjb import database
from tpjb import surrogate as sg
from tpjb.bearing.solve import solve_point
from tpjb.config import load_bearing

PAPER = "config/bearings/cerda-varela-santos-2012.yaml"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--physics", default="ethd", choices=("isothermal", "thd", "ethd"))
    ap.add_argument("--modes-per-pad", type=int, default=2)
    ap.add_argument("--circumferential", type=int, default=20)
    ap.add_argument("--axial", type=int, default=6)
    args = ap.parse_args()
    b = load_bearing(PAPER, mesh={"circumferential": args.circumferential, "axial": args.axial, "radial": 2})
    mpp = args.modes_per_pad if args.physics == "ethd" else 1

    def point(s: float, p: float):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            r = solve_point(b, speed_rpm=float(s), load_n=1918.0, p_inj_bar=float(p), physics=args.physics,
                            modes_per_pad=mpp)
        ds = database.point_dataset(r.to_json_dict(), speed_rpm=float(s), p_inj_bar=float(p))
        if r.converged:
            ds["B_inj_full"] = database.control_dataarray(r, None)
        return ds

    t0 = time.process_time()
    S, P = np.meshgrid([3000, 5250, 7500, 9750, 12000], [0, 10, 20, 30, 40], indexing="ij")
    train = database.combine_points([point(s, p) for s, p in zip(S.ravel(), P.ravel(), strict=True)])
    rng = np.random.default_rng(5)
    hs, hp = rng.uniform(3500, 11500, 8), rng.uniform(2, 38, 8)
    hold = database.combine_points([point(s, p) for s, p in zip(hs, hp, strict=True)])
    t1 = time.process_time()
    print(f"{args.physics}, modes_per_pad {mpp}, mesh {args.circumferential} x {args.axial}: "
          f"{int(train.converged.sum())}/25 training and {int(hold.converged.sum())}/8 held-out points "
          f"converged, solves {t1 - t0:.1f} s CPU")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sur = sg.fit(train, ["K_reduced", "C_reduced", "B_inj_journal", "B_inj_reduced", "B_inj_pad"])
    print(f"fit: {len(sur.outputs)} outputs, {time.process_time() - t1:.1f} s CPU")
    print(f"{'output':24s} {'transform':9s} {'nrmse':>9s} {'max_rel':>9s} {'cov_2σ':>7s}")
    for r in sg.validate(sur, hold):
        print(f"{r['output']:24s} {r['transform']:9s} {r['nrmse']:9.2e} {r['max_rel_error']:9.2e} "
              f"{r['coverage_2sigma']:7.2f}")


if __name__ == "__main__":
    main()
