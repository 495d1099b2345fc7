"""EHD benchmark: the paper's bearing with flexible pads (tilt + first bending mode), the modal
basis read from NetCDF as the pipeline caches it, isothermal μ = 0.014 Pa s, 1918 N.

Prints the median wall and CPU time of equilibrium + full coefficients over 5 runs at 4500 and
9000 rpm, and the change of h_min and K_yy from rigid to flexible pads.

    python benchmarks/bench_ehd.py
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import statistics  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

from tpjb.bearing.flexible import pad_basis_for  # noqa: E402
from tpjb.bearing.solve import solve_point  # noqa: E402
from tpjb.config import load_bearing  # noqa: E402
from tpjb.pad.basis import PadBasis  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    b = load_bearing(ROOT / "config/bearings/cerda-varela-santos-2012.yaml")
    c0 = time.process_time()
    basis = pad_basis_for(b, 2)
    print(f"modal basis (tilt + 1 bending): {time.process_time() - c0:.1f} s CPU, bending mode at "
          f"{basis.frequencies_hz[1]:.0f} Hz")
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "basis.nc"
        basis.to_netcdf(path)
        cached = PadBasis.from_netcdf(path)
    print(f"{'rpm':>6} {'wall s':>7} {'cpu s':>7} {'h_min rigid':>12} {'h_min flex':>11} {'Kyy rigid':>10} "
          f"{'Kyy flex':>9}  (um, MN/m)")
    for rpm in (4500, 9000):
        rigid = solve_point(b, speed_rpm=rpm, load_n=1918, viscosity_pa_s=0.014)
        wall, cpu = [], []
        for _ in range(5):
            t = time.process_time()
            r = solve_point(b, speed_rpm=rpm, load_n=1918, viscosity_pa_s=0.014, modes_per_pad=2,
                            basis=cached)
            cpu.append(time.process_time() - t)
            wall.append(r.wall_time)
        print(f"{rpm:6d} {statistics.median(wall):7.3f} {statistics.median(cpu):7.3f} "
              f"{rigid.h_min * 1e6:12.3f} {r.h_min * 1e6:11.3f} {rigid.reduced()[0][1, 1] / 1e6:10.2f} "
              f"{r.reduced()[0][1, 1] / 1e6:9.2f}" + ("" if r.converged else "  NOT CONVERGED"))


if __name__ == "__main__":
    main()
