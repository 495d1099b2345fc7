"""surrogate: fit the GP surrogate on grid + design points, validate it on the held-out points."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "surrogate", threads=False)

import numpy as np  # noqa: E402

from tpjb import database, surrogate  # noqa: E402
from tpjb.io.atomic import write_text_atomic  # noqa: E402

pts = database.read(snakemake.input[0])
role = pts["role"].values.astype(str)
train = pts.isel(point=np.flatnonzero(role != "holdout"))
hold = pts.isel(point=np.flatnonzero(role == "holdout"))
sur = surrogate.fit(train, snakemake.params.outputs, n_restarts=snakemake.params.n_restarts,
                    random_state=snakemake.params.seed)
sur.save(snakemake.output.model)
rows = surrogate.validate(sur, hold) if hold.sizes["point"] else []
write_text_atomic(snakemake.output.validation, surrogate.rows_to_csv(rows))
