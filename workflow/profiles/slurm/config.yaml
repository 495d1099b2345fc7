# SLURM profile (snakemake-executor-plugin-slurm 2.x, `pip install -e ".[pipeline,slurm]"`), run from a
# login node:  snakemake --workflow-profile workflow/profiles/slurm
# Tested on a real (one-node) cluster by `make test-cluster`; what a site changes is in docs/cluster.md.
# Account and partition are not set here: the plugin guesses the account from your past jobs and uses
# the cluster's default partition. To set them, add `slurm_account: ...` / `slurm_partition: ...` under
# default-resources below (a command-line --default-resources replaces this whole block).
executor: slurm
# The grid point by point (grid.jobs: point): every point its own job, all of them in parallel across
# the cluster's nodes; the default chain jobs (one per injection pressure, its points in one process)
# pay the start-up once but run a chain's points one after another, which suits 2 cores, not a
# cluster. A command-line --config replaces this line: repeat it there.
config: ["grid={jobs: point}"]
jobs: 200                      # jobs (array tasks count one each) in the queue at once: keep below your
                               # site's MaxSubmitJobs per user
latency-wait: 60               # shared file systems are slow to show new files
rerun-incomplete: true
keep-going: true
show-failed-logs: true         # a failed job's rule log and SLURM log (the memory/time-limit line) on screen
retries: 2                     # a cancelled, failed or preempted job is resubmitted twice, with 2x and 3x
                               # the memory and time where the resources below say `* attempt` (two, as
                               # an array task can fail for its array's first task: docs/cluster.md)
slurm-array-jobs: ethd_point   # the grid points of a scheduling round go out as one job array
slurm-array-limit: 100         # tasks per array (the plugin also caps it at the site's MaxArraySize - 1)
slurm-init-seconds-before-status-checks: 20   # first status query after a submission; the plugin then
                               # adds 10 s per query without news (at most 180 s) and resets on news
default-resources:
  mem_mb: "1000*attempt"       # every rule measured <= 200 MB on the paper case, plus ~200 MB of Snakemake
  runtime: "10*attempt"        # minutes; every rule measured <= 70 s on the paper case
# ethd_point takes mem_mb and runtime from the config (resources.ethd_point_mem_mb, default 2000;
# resources.ethd_point_runtime_min, default 10), so the grid's request is sized per study: it is
# deliberately not overridden here (set-resources would win over the config).
set-resources:
  modal_basis:                 # Hex20 pad eigenproblem: 1.1 GB, 18 s at the paper mesh
    mem_mb: "3000*attempt"
    runtime: "20*attempt"
  thermal_influence:           # one bordered sparse LU of pad conduction + elasticity: 2.4 GB, 17-19 s
    mem_mb: "3000*attempt"     # CPU at the paper mesh (the passive and comparison maps alike)
    runtime: "20*attempt"
  passive_thermal_influence:
    mem_mb: "3000*attempt"
    runtime: "20*attempt"
  compare_thermal_influence:
    mem_mb: "3000*attempt"
    runtime: "20*attempt"
