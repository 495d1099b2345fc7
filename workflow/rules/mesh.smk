rule mesh:
    """Film (Q8) mesh of one pad of the bearing, as NetCDF (node coordinates, connectivity, edges)."""
    input:
        bearing=lambda wc: repo_file(config["bearings"][wc.bearing]["file"]),
    output:
        f"{RESULTS}/mesh/{{bearing}}.nc",
    params:
        mesh=config["solver"]["mesh"],
    priority: PRIORITY_SETUP
    log:
        f"{LOGS}/mesh/{{bearing}}.log",
    benchmark:
        f"{BENCH}/mesh/{{bearing}}.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/mesh.py"


rule modal_basis:
    """Pad modal basis (tilt + bending modes, tpjb.pad) with the film mesh it is attached to."""
    input:
        bearing=lambda wc: repo_file(config["bearings"][wc.bearing]["file"]),
        mesh=f"{RESULTS}/mesh/{{bearing}}.nc",
    output:
        f"{RESULTS}/modal/{{bearing}}.nc",
    params:
        mesh=config["solver"]["mesh"],
        modes_per_pad=config["solver"]["modes_per_pad"],
    priority: PRIORITY_SETUP
    log:
        f"{LOGS}/modal/{{bearing}}.log",
    benchmark:
        f"{BENCH}/modal/{{bearing}}.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/modal_basis.py"


rule thermal_influence:
    """The pad's thermal influence map (film-face distortion as a linear map of the pad's boundary
    temperatures, tpjb.pad.thermal.ThermalInfluence): built once, so that no ETHD grid point has to
    factorise the pad's elasticity."""
    input:
        bearing=lambda wc: repo_file(config["bearings"][wc.bearing]["file"]),
    output:
        f"{RESULTS}/thermal/{{bearing}}.nc",
    params:
        mesh=config["solver"]["mesh"],
    priority: PRIORITY_SETUP
    log:
        f"{LOGS}/thermal/{{bearing}}.log",
    benchmark:
        f"{BENCH}/thermal/{{bearing}}.tsv"
    resources:
        # one bordered sparse LU of the pad's conduction and elasticity: 2.4 GB peak on the paper mesh
        mem_mb=3000,
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/thermal_influence.py"
