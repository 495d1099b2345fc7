"""rotor_static: the static load of each bearing database (config load_n, else the rotor statics)."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "rotor_static", threads=False)

from tpjb.io.atomic import write_json_atomic  # noqa: E402
from tpjb.stages.rotor import static_loads  # noqa: E402

rotor = snakemake.input.rotor[0] if snakemake.input.rotor else None
write_json_atomic(snakemake.output[0], static_loads(snakemake.params.bearings, rotor), indent=2,
                  sort_keys=True)
