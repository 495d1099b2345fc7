# Tiny configuration for the workflow test (tests/workflow/test_pipeline.py): coarse mesh, 2 x 2 grid,
# isothermal physics, a few surrogate points, a short rotor sweep. Everything else takes the schema's
# defaults. Paths are relative to the repository (the test runs in a temporary directory).
bearings:
  bearing2:
    file: config/bearings/cerda-varela-santos-2012.yaml
    load_n: 1918.0
    rotor_nodes: [8, 50]
solver:
  physics: isothermal
  viscosity_pa_s: 0.014
  modes_per_pad: 1
  mesh: {circumferential: 16, axial: 4, radial: 1}
grid:
  speeds_rpm: [4500, 9000]
  p_inj_bar: [0, 40]
design:
  n_points: 3
  n_holdout: 2
surrogate:
  n_restarts: 0
rotor:
  file: config/rotors/compressor-391kg.yaml
  n_modes: 4
  campbell_speeds_rpm: {start: 4500, stop: 9000, num: 3}
  unbalance_speeds_rpm: {start: 4500, stop: 9000, num: 7}
figures:
  field_speeds_rpm: [4500]
debug:
  fail_points: [[9000, 40]]
active:                          # the closed-loop stage at two speeds, PD only (an LQR design is a Riccati solve)
  controllers: [config/controllers/pd-example.yaml]
  speeds_rpm: {start: 4500, stop: 9000, num: 2}
schedule:
  speeds_rpm: {start: 4500, stop: 9000, num: 3}
  confirm_speeds_rpm: [6000]
onset:
  speeds_rpm: {start: 4500, stop: 9000, num: 3}
  cross_coupling_n_m: [0, 1.0e+7, 4.0e+7]
sensitivity:
  unbalance_speeds_rpm: {start: 4500, stop: 9000, num: 6}
