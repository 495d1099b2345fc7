# SLURM profile (snakemake-executor-plugin-slurm, `pip install -e ".[pipeline,slurm]"`).
# Use from a login node:  snakemake --workflow-profile workflow/profiles/slurm
# Site-specific values (account, partition) are placeholders: set them here or on the command line
# (--default-resources slurm_account=... slurm_partition=...). Sizes come from the benchmark files
# of a local run (results/benchmarks/, see docs/cluster.md): one bearing solve is a single-threaded
# Python process; max_rss and wall time per rule are listed there.
executor: slurm
jobs: 200                      # concurrent SLURM jobs (the grid is embarrassingly parallel)
latency-wait: 60               # shared file systems are slow to show new files
rerun-incomplete: true
keep-going: true
retries: 1                     # a node failure costs one retry; solver non-convergence does not fail a job
slurm-array-jobs: ethd_point   # the grid points go out as job arrays (one array per submission batch)
slurm-array-limit: 100
default-resources:
  slurm_account: "CHANGE_ME"
  slurm_partition: "CHANGE_ME"
  mem_mb: 1000
  runtime: 10                  # minutes
  cpus_per_task: 1
set-resources:
  ethd_point:                  # ETHD at the paper mesh; raise with the mesh (config resources.*)
    mem_mb: 2000
    runtime: 30
  modal_basis:                 # Hex20 pad eigenproblem: 1.1 GB peak at the paper mesh
    mem_mb: 3000
    runtime: 20
  thermal_influence:           # pad elastic factorisation + 2533 solves: 1.4 GB, 63 s at the paper mesh
    mem_mb: 3000
    runtime: 20
  surrogate:
    mem_mb: 2000
    runtime: 20
  rotor_campbell:
    mem_mb: 2000
    runtime: 30
  rotor_stability:
    mem_mb: 2000
    runtime: 30
  rotor_unbalance:
    mem_mb: 2000
    runtime: 30
