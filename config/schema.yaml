$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Configuration of the tpjb pipeline (validated by the Snakefile with snakemake.utils.validate,
  which also fills the defaults given here). Units are in the key names (rpm, bar, n = newton,
  pa_s); the library converts them to SI once.
type: object
additionalProperties: false
properties:
  results_dir:
    description: where every output, log and benchmark goes (keep it under results/, which git ignores)
    type: string
    default: results
  bearings:
    description: one coefficient database per entry; the key is the {bearing} wildcard
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[A-Za-z0-9_-]+$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [file]
      properties:
        file: {type: string, description: "bearing YAML (docs/contracts.md), relative to the repository"}
        load_n:
          description: static load [N]; null takes it from the rotor's static solution (rotor_static)
          type: [number, "null"]
          default: null
          exclusiveMinimum: 0
        load_angle_deg: {type: number, default: 270.0, description: "direction the load acts in, from +x"}
        rotor_nodes:
          description: rotor nodes whose bearing this database serves (rotor studies)
          type: array
          items: {type: integer, minimum: 1}
          default: []
  solver:
    type: object
    additionalProperties: false
    default: {}
    properties:
      physics: {enum: [isothermal, thd, ethd], default: ethd}
      modes_per_pad: {type: integer, minimum: 1, default: 1, description: "pad coordinates per pad (1 = rigid tilt only)"}
      cavitation: {enum: [gumbel, reynolds], default: gumbel}
      viscosity_pa_s:
        description: constant viscosity for isothermal physics [Pa s]; null = from the oil's law
        type: [number, "null"]
        default: null
      mesh:
        description: override of the bearing file's mesh block (null keeps the file's)
        type: [object, "null"]
        default: null
        additionalProperties: false
        properties:
          circumferential: {type: integer, minimum: 2}
          axial: {type: integer, minimum: 1}
          radial: {type: integer, minimum: 1}
          half_symmetry: {type: boolean}
  grid:
    description: the tensor grid of the database (speed x injection pressure)
    type: object
    additionalProperties: false
    default: {}
    properties:
      speeds_rpm:
        description: explicit list, or {start, stop, step} inclusive of stop
        default: {start: 3000, stop: 12000, step: 750}
        oneOf:
          - {type: array, minItems: 2, items: {type: number, exclusiveMinimum: 0}}
          - type: object
            additionalProperties: false
            required: [start, stop, step]
            properties:
              start: {type: number, exclusiveMinimum: 0}
              stop: {type: number, exclusiveMinimum: 0}
              step: {type: number, exclusiveMinimum: 0}
      p_inj_bar:
        type: array
        minItems: 2
        items: {type: number, minimum: 0}
        default: [0, 20, 40]
      passive:
        description: >-
          also solve the bearing without injection holes (the passive baseline) on the grid's speeds
          into database/{bearing}_passive.nc, with the rotor studies *_passive.nc
        type: boolean
        default: true
      compare_film_walls:
        description: >-
          with ETHD physics, also solve the grid with this film wall model (default the paper's
          thickness-averaged adiabatic film) into database/{bearing}_{model}.nc, drawn dashed in
          Fig. 8's counterpart beside the configured model; null skips it
        enum: [null, adiabatic, conductive, cross_film]
        default: adiabatic
      jobs:
        description: >-
          how the grid is solved: chain = one job per bearing variant and injection pressure, its
          speeds solved in one process as a continuation chain (one start-up, each point from its
          neighbour's converged state); point = one job per point (a cluster's fan-out)
        enum: [chain, point]
        default: chain
  design:
    description: space-filling (scrambled Halton) points for the surrogate, and held-out points
    type: object
    additionalProperties: false
    default: {}
    properties:
      n_points: {type: integer, minimum: 0, default: 12}
      n_holdout: {type: integer, minimum: 0, default: 6}
      seed: {type: integer, default: 2012}
      speed_range_rpm:
        type: array
        items: {type: number, exclusiveMinimum: 0}
        minItems: 2
        maxItems: 2
        default: [3000, 12000]
      p_inj_range_bar:
        type: array
        items: {type: number, minimum: 0}
        minItems: 2
        maxItems: 2
        default: [0, 40]
  surrogate:
    type: object
    additionalProperties: false
    default: {}
    properties:
      outputs:
        description: database variables to fit (null = tpjb.surrogate.DEFAULT_OUTPUTS)
        type: [array, "null"]
        items: {type: string}
        default: null
      n_restarts: {type: integer, minimum: 0, default: 3}
      seed: {type: integer, default: 0}
  rotor:
    type: object
    additionalProperties: false
    default: {}
    properties:
      file:
        description: rotor YAML (docs/contracts.md); null skips the rotor stages
        type: [string, "null"]
        default: null
      coefficients:
        description: where the rotor studies take the bearing coefficients from
        enum: [database, surrogate]
        default: database
      reduced:
        description: use the synchronously reduced 2x2 sets instead of the full sets with pad DOFs
        type: boolean
        default: false
      n_modes: {type: integer, minimum: 1, default: 8}
      campbell_speeds_rpm:
        type: object
        additionalProperties: false
        default: {start: 3000, stop: 12000, num: 19}
        properties:
          start: {type: number, exclusiveMinimum: 0}
          stop: {type: number, exclusiveMinimum: 0}
          num: {type: integer, minimum: 2}
      unbalance_speeds_rpm:
        type: object
        additionalProperties: false
        default: {start: 3000, stop: 12000, num: 91}
        properties:
          start: {type: number, exclusiveMinimum: 0}
          stop: {type: number, exclusiveMinimum: 0}
          num: {type: integer, minimum: 2}
      unbalance_cases:
        description: unbalance case names of the rotor file (null = all)
        type: [array, "null"]
        items: {type: string}
        default: null
      probe_node: {type: integer, minimum: 1, default: 28}
  onset:
    description: >-
      instability onset map (API 617 Level I): destabilising cross-coupling shared by the impeller
      nodes, onset speed per case (passive, each grid pressure) -> rotor/onset_map.nc
    type: object
    additionalProperties: false
    default: {}
    properties:
      nodes:
        description: rotor nodes sharing the cross-coupling equally (the impellers)
        type: array
        minItems: 1
        items: {type: integer, minimum: 1}
        default: [20, 24, 28, 32, 36]
      cross_coupling_n_m:
        description: swept total cross-coupling Q [N/m], ascending (Wachel's q_A and 10 q_A are added)
        type: array
        minItems: 1
        items: {type: number, minimum: 0}
        default: [0, 5.0e+6, 1.0e+7, 2.0e+7, 4.0e+7]
      speeds_rpm:
        description: speed grid of the onset search (linear interpolation of the log decrement between)
        type: object
        additionalProperties: false
        default: {start: 3000, stop: 12000, num: 13}
        properties:
          start: {type: number, exclusiveMinimum: 0}
          stop: {type: number, exclusiveMinimum: 0}
          num: {type: integer, minimum: 2}
      stages:
        description: >-
          stage data for Wachel's anticipated cross-coupling q_A at the maximum continuous speed
          (one entry per stage); null = no q_A
        type: [object, "null"]
        default: null
        additionalProperties: false
        required: [power_kw, impeller_diameter_mm, discharge_width_mm]
        properties:
          power_kw: {type: array, minItems: 1, items: {type: number, minimum: 0}}
          impeller_diameter_mm: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
          discharge_width_mm: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
          density_ratio: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
  schedule:
    description: >-
      scheduled injection pressure (active/schedule.nc): per speed, the pressure that minimises the
      unbalance case's amplitude at the probe, from the surrogate, with film limits on the mean less
      (or plus) k_sigma standard deviations
    type: object
    additionalProperties: false
    default: {}
    properties:
      case:
        description: unbalance case of the rotor file (null = its first)
        type: [string, "null"]
        default: null
      speeds_rpm:
        type: object
        additionalProperties: false
        default: {start: 3000, stop: 12000, num: 19}
        properties:
          start: {type: number, exclusiveMinimum: 0}
          stop: {type: number, exclusiveMinimum: 0}
          num: {type: integer, minimum: 2}
      h_min_limit_m:
        description: minimum film thickness allowed [m]
        type: number
        exclusiveMinimum: 0
        default: 1.5e-05
      T_max_limit_c:
        description: peak film temperature allowed [degC] (not applied without temperatures)
        type: number
        default: 110.0
      k_sigma:
        description: standard deviations of conservatism on the limits
        type: number
        minimum: 0
        default: 2.0
      p_inj_max_bar:
        description: upper bound of the pressure (null = the grid's largest)
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
      confirm_speeds_rpm:
        description: speeds at which the optimum is checked by direct bearing solves (empty = none)
        type: array
        items: {type: number, exclusiveMinimum: 0}
        default: [4500, 9000, 12000]
  active:
    description: >-
      closed-loop active lubrication (active/closed_loop.nc): the rotor file's bearings solved
      isothermally at mu(T_supply) (the control coefficients need the film state), each controller
      file's loop closed and compared with its bias pressure held fixed
    type: object
    additionalProperties: false
    default: {}
    properties:
      controllers:
        description: controller files (docs/active.md); empty = no closed-loop stage
        type: array
        items: {type: string}
        default: [config/controllers/pd-example.yaml, config/controllers/lqr-example.yaml]
      speeds_rpm:
        type: object
        additionalProperties: false
        default: {start: 3000, stop: 12000, num: 5}
        properties:
          start: {type: number, exclusiveMinimum: 0}
          stop: {type: number, exclusiveMinimum: 0}
          num: {type: integer, minimum: 2}
  sensitivity:
    description: >-
      the rotor conclusions re-evaluated for the assumed rotor's variants (shaft diameters +-5 %, disk
      inertias +-20 %, bearing span +-5 %) -> rotor/sensitivity.nc (needs grid.passive)
    type: object
    additionalProperties: false
    default: {}
    properties:
      enabled: {type: boolean, default: true}
      unbalance_speeds_rpm:
        type: object
        additionalProperties: false
        default: {start: 3000, stop: 12000, num: 46}
        properties:
          start: {type: number, exclusiveMinimum: 0}
          stop: {type: number, exclusiveMinimum: 0}
          num: {type: integer, minimum: 2}
  figures:
    type: object
    additionalProperties: false
    default: {}
    properties:
      field_speeds_rpm:
        description: speeds of the pressure/temperature field figures (paper Figs 6, 7); added to the grid points
        type: array
        items: {type: number, exclusiveMinimum: 0}
        default: [4500, 9000]
      format: {enum: [png, pdf, svg], default: png}
      dpi: {type: integer, minimum: 50, default: 120}
  validation:
    type: object
    additionalProperties: false
    default: {}
    properties:
      literature_dir: {type: string, default: data/literature}
  resources:
    description: per-job resources for cluster profiles (sized from the benchmarks, docs/cluster.md)
    type: object
    additionalProperties: false
    default: {}
    properties:
      ethd_point_mem_mb: {type: integer, minimum: 100, default: 2000}
      ethd_point_runtime_min: {type: integer, minimum: 1, default: 10}
  debug:
    type: object
    additionalProperties: false
    default: {}
    properties:
      stop_chains_after:
        description: >-
          chain jobs stop with an error after solving this many points (tests of their resumption);
          null = never
        type: [integer, "null"]
        minimum: 1
        default: null
      fail_points:
        description: "[rpm, bar] points recorded as failed without solving (tests of failure handling)"
        type: array
        items:
          type: array
          items: {type: number}
          minItems: 2
          maxItems: 2
        default: []
required: [bearings]
