"""The start of a pipeline job script (Snakemake's ``script:`` directive).

Every job script begins the same way: the BLAS and OpenMP thread counts set to the rule's
``threads`` (before numpy is first imported: the libraries read them on loading), the job's log
file as the root logger's destination, and warnings routed into it (extrapolation, starvation and
similar warnings belong in the rule's log, not on the terminal). This module imports nothing heavy,
so a script can call :func:`start_job` before it imports numpy.
"""

from __future__ import annotations

import logging
import os
from typing import Any

#: environment variables that bound the threads of the BLAS / OpenMP runtimes
THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")
LOG_FORMAT = "%(asctime)s %(levelname)s %(name)s: %(message)s"


def start_job(snakemake: Any, name: str, *, threads: bool = True) -> logging.Logger:
    """Configure a job script's process and return its logger ``name``.

    Parameters
    ----------
    snakemake : the ``snakemake`` object Snakemake injects into the script (``log[0]`` is the job's
        log file, ``threads`` the rule's threads).
    name : the logger's name (the rule's).
    threads : set the thread variables (unless already set in the environment) to the rule's
        threads; call before numpy is imported for them to take effect.
    """
    if threads:
        for var in THREAD_VARIABLES:
            os.environ.setdefault(var, str(snakemake.threads))
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, force=True, format=LOG_FORMAT)
    logging.captureWarnings(True)
    return logging.getLogger(name)
