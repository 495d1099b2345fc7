# The paper's physics (ETHD: THD loop with flexible, conducting pads) on a coarser mesh (24 x 8 x 2)
# and grid (33 points, plus 21 with the paper's adiabatic film for Fig. 8): a quick look, 4.2 min CPU
# on 2 cores (9 min wall on a loaded machine). Run it with
#   snakemake --cores 2 --workflow-profile workflow/profiles/default --configfile config/ethd.yaml
# Its outputs go to results/ethd_case/ and leave the default (paper-mesh) run in results/ alone.
results_dir: results/ethd_case
bearings:
  bearing2:
    file: config/bearings/cerda-varela-santos-2012.yaml
    load_n: null                 # from the rotor statics (about 1917 N)
    load_angle_deg: 270
    rotor_nodes: [8, 50]
solver:
  physics: ethd
  modes_per_pad: 2               # tilt + 1 bending mode per pad
  cavitation: gumbel
  mesh: {circumferential: 24, axial: 8, radial: 2, half_symmetry: true}
grid:
  speeds_rpm: {start: 3000, stop: 12000, step: 1500}
  p_inj_bar: [0, 20, 40]
design:
  n_points: 8
  n_holdout: 4
rotor:
  file: config/rotors/compressor-391kg.yaml
  coefficients: database
figures:
  field_speeds_rpm: [4500, 9000]
