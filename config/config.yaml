# The paper's case (Cerda Varela & Santos 2012): bearing 2 of the compressor, 0/20/40 bar injection,
# speeds 3000-12000 rpm. Keys and defaults: config/schema.yaml; what each block does: config/README.md.
bearings:
  bearing2:
    file: config/bearings/cerda-varela-santos-2012.yaml
    # Static load [N]; null takes it from the rotor's static solution (rotor_static): the 391 kg
    # rotor on its two bearings, about 1918 N each (the mean of the two serves both).
    load_n: null
    load_angle_deg: 270          # load acts in -y, close to pad 4's pivot (276 deg)
    rotor_nodes: [8, 50]         # rotor nodes this database serves (bearing 1 = bearing 2)

solver:
  # The paper's physics (ETHD: THD loop, flexible conducting pads, thermal growth) on the paper mesh,
  # with the film temperature resolved across the film (the bearing file's thermal.film_walls,
  # default cross_film; docs/theory/energy.md §11): 69 points plus 13 without holes, 15-17 s CPU per
  # point on a loaded machine; every point of the grid converged in 7-8 outer iterations.
  # With thermal.film_walls: adiabatic (the paper's film) the pad's thermal influence map is built
  # once by the thermal_influence rule and a point costs 2-6 s, but a few injected points may not
  # settle (the stagnation zone where a hole's backflow meets the leading-edge inflow, §9).
  # isothermal (mu = viscosity_pa_s) runs the same grid in about 1.5 min.
  physics: ethd                  # isothermal | thd | ethd
  modes_per_pad: 2               # pad coordinates per pad: tilt + 1 bending mode (basis from modal_basis); 1 = rigid
  cavitation: gumbel             # the paper's choice; reynolds = Swift-Stieber complementarity
  viscosity_pa_s: 0.014          # constant viscosity (isothermal only); null = mu at the supply temperature
  mesh: null                     # override of the bearing file's mesh block, e.g. {circumferential: 24, axial: 8}

grid:
  speeds_rpm: {start: 3000, stop: 12000, step: 750}
  p_inj_bar: [0, 20, 40]
  # the bearing without holes too (the paper's baseline; 0 bar with open holes vents the film):
  # the same speeds and physics, 13 more points and its own pad thermal map (about +2 min CPU)
  passive: true
  compare_film_walls: adiabatic  # the paper's averaged adiabatic film on the grid too (Fig. 8, dashed); null = skip
  # chain: one job per bearing variant and pressure solves its speeds from the fastest down, each
  # point from its neighbour's converged state (one start-up per chain); point: one job per point
  # (a cluster's fan-out; the SLURM profile sets it). docs/pipeline.md, "How the grid is solved".
  jobs: chain

design:                          # surrogate training points besides the grid, and held-out points
  n_points: 20
  n_holdout: 10
  seed: 2012
  speed_range_rpm: [3000, 12000]
  p_inj_range_bar: [0, 40]

surrogate:
  outputs: null                  # null = tpjb.surrogate.DEFAULT_OUTPUTS
  n_restarts: 3

rotor:
  file: config/rotors/compressor-391kg.yaml   # null skips the rotor stages
  coefficients: database         # database | surrogate
  reduced: false                 # true: 2x2 reduced sets instead of full sets with pad DOFs
  n_modes: 8
  campbell_speeds_rpm: {start: 3000, stop: 12000, num: 19}
  unbalance_speeds_rpm: {start: 3000, stop: 12000, num: 91}
  unbalance_cases: null          # null = every case of the rotor file
  probe_node: 28

figures:
  field_speeds_rpm: [4500, 9000]
  format: png
