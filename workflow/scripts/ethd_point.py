"""ethd_point: one bearing solve; always writes its file (a failure is recorded, not raised)."""
import json
import os

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "ethd_point")

from tpjb import database  # noqa: E402
from tpjb.config.pipeline import stop_on_config_error  # noqa: E402
from tpjb.database.chain import read_start_states  # noqa: E402

s = dict(snakemake.params.settings)
with open(snakemake.input.loads) as f:
    load = json.load(f)[snakemake.wildcards.bearing]
s.pop("load_angle_deg")
configured = s.pop("bearing_file")  # recorded as configured when it resolves from here
bearing_file = configured if os.path.exists(configured) else snakemake.input.bearing
influence = snakemake.input.influence[0] if snakemake.input.influence else None
start = read_start_states(snakemake.input.start).get((snakemake.params.speed_rpm, snakemake.params.p_inj_bar))
ds = database.solve_point_dataset(bearing_file, speed_rpm=snakemake.params.speed_rpm,
                                  p_inj_bar=snakemake.params.p_inj_bar, load_n=load["load_n"],
                                  load_angle_deg=load["load_angle_deg"],
                                  force_failure=snakemake.params.force_failure,
                                  basis_file=snakemake.input.modal[0] if snakemake.input.modal else None,
                                  influence_file=influence, start=start, **s)
stop_on_config_error(ds.attrs)  # bad input stops the run; a solver failure is recorded
database.write(ds, snakemake.output[0])
