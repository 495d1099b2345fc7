"""ethd_chain: one injection pressure's points in one process (tpjb.database.chain); every point file
written as soon as it is solved (a failure is recorded, not raised), finished points kept in the store."""
import json
import os

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "ethd_chain")

from tpjb.config.pipeline import stop_on_config_error  # noqa: E402
from tpjb.database.chain import ChainPoint, read_start_states, solve_chain  # noqa: E402
from tpjb.database.points import PointInputs  # noqa: E402
from tpjb.database.store import PointStore, chain_base  # noqa: E402

s = dict(snakemake.params.settings)
with open(snakemake.input.loads) as f:
    load = json.load(f)[snakemake.wildcards.bearing]
configured = s["bearing_file"]  # recorded as configured when it resolves from here
bearing_file = configured if os.path.exists(configured) else snakemake.input.bearing
basis = snakemake.input.modal[0] if snakemake.input.modal else None
influence = snakemake.input.influence[0] if snakemake.input.influence else None
inputs = PointInputs(bearing_file, physics=s["physics"], modes_per_pad=s["modes_per_pad"], mesh=s["mesh"],
                     basis_file=basis, influence_file=influence)
points = [ChainPoint(float(rpm), kpa / 100.0, path, on, fail)
          for rpm, kpa, on, fail, path in snakemake.params.points]
base = chain_base(bearing_file=snakemake.input.bearing, settings=s, load_n=load["load_n"],
                  load_angle_deg=load["load_angle_deg"], basis_file=basis, influence_file=influence)
log.info("chain at %g bar: %d points (%d on the chain), store %s", snakemake.params.p_inj_bar, len(points),
         sum(p.on_chain for p in points), snakemake.params.store)
solve_chain(inputs, points, load_n=load["load_n"], load_angle_deg=load["load_angle_deg"],
            cavitation=s["cavitation"], viscosity_pa_s=s["viscosity_pa_s"],
            starts=read_start_states(snakemake.input.start), store=PointStore(snakemake.params.store),
            base=base, checked=lambda ds: stop_on_config_error(ds.attrs),  # bad input stops the run
            stop_after=snakemake.params.stop_after)
