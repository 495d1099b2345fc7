# tpjb pipeline: mesh -> modal basis -> grid of bearing solves -> coefficient database -> surrogate
# -> rotor studies -> validation and paper figures -> report. See docs/pipeline.md.
from snakemake.utils import min_version

min_version("8.20")


report: "workflow/report/workflow.rst"


# config/config.yaml is the paper case; `--configfile X` replaces it (no merge with the paper case).
if not workflow.overwrite_configfiles:

    configfile: "config/config.yaml"


# the config files re-read strictly (no aliases or duplicate keys) before the schema walks them
from tpjb.config.pipeline import check_config_files, exit_on_config_error, validate_config

exit_on_config_error(check_config_files, workflow.configfiles)
exit_on_config_error(validate_config, config, f"{workflow.basedir}/config/schema.yaml")


include: "workflow/rules/common.smk"
include: "workflow/rules/rotor_static.smk"
include: "workflow/rules/mesh.smk"
include: "workflow/rules/ethd.smk"
include: "workflow/rules/database.smk"
include: "workflow/rules/compare.smk"
include: "workflow/rules/chains.smk"
include: "workflow/rules/surrogate.smk"
include: "workflow/rules/rotor.smk"
include: "workflow/rules/active.smk"
include: "workflow/rules/validation.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/report.smk"


rule all:
    input:
        all_targets(),
    default_target: True
