# A rotor file to start from (docs/rotor_file.md explains every key). A small single-stage machine:
# a 0.9 m steel shaft, an impeller between two bearings, a coupling hub overhung at one end, a
# labyrinth seal beside the impeller. Lengths in mm, masses in kg, inertias in kg m^2, coefficients
# in N/m and N s/m, unbalance in g mm. Check it with:  tpjb check docs/examples/rotor_template.yaml
name: template-pump                  # optional label, shown in outputs and plot titles
speed_range_rpm: [3000, 9000]        # operating range [min, max]; max = maximum continuous speed (API 617)
probe_node: 7                        # default probe of `tpjb rotor unbalance` (optional)
shear_coefficient: cowper            # Timoshenko shear coefficient: cowper (default) | hutchinson
damping_ratio: 0.001                 # shaft material damping: Rayleigh, this zeta on the first two free-free modes

materials:                           # any names, used by the shaft entries
  steel: {youngs_modulus_gpa: 205, shear_modulus_gpa: 79, density_kg_m3: 7850}

shaft:                               # one entry per element, by its LEFT node; nodes are numbered from the first
  - {node: 1, length_mm: 60, outer_diameter_mm: 80, inner_diameter_mm: 0, material: steel}      # coupling end
  - {node: 2, length_mm: 50, outer_diameter_mm: 101.6, inner_diameter_mm: 0, material: steel}   # journal 1 (node 2)
  - {node: 3, length_mm: 50, outer_diameter_mm: 101.6, inner_diameter_mm: 0, material: steel}
  - {node: 4, length_mm: 100, outer_diameter_mm: 110, inner_diameter_mm: 0, material: steel}
  - {node: 5, length_mm: 100, outer_diameter_mm: 120, inner_diameter_mm: 0, material: steel}
  - {node: 6, length_mm: 80, outer_diameter_mm: 120, inner_diameter_mm: 0, material: steel}
  - {node: 7, length_mm: 80, outer_diameter_mm: 120, inner_diameter_mm: 0, material: steel}    # impeller seat
  - {node: 8, length_mm: 100, outer_diameter_mm: 120, inner_diameter_mm: 0, material: steel}
  - {node: 9, length_mm: 100, outer_diameter_mm: 110, inner_diameter_mm: 0, material: steel}
  - {node: 10, length_mm: 50, outer_diameter_mm: 101.6, inner_diameter_mm: 0, material: steel}  # journal 2 (node 11)
  - {node: 11, length_mm: 50, outer_diameter_mm: 101.6, inner_diameter_mm: 0, material: steel}
  - {node: 12, length_mm: 80, outer_diameter_mm: 90, inner_diameter_mm: 0, material: steel}     # thrust end
  # a hollow shaft: inner_diameter_mm > 0; a shrink-fitted sleeve: a second entry with the same node
  # and length (a concentric layer) and its own material

disks:                               # rigid disks at nodes
  - {node: 1, name: coupling, mass_kg: 8.0, polar_inertia_kg_m2: 0.030, diametral_inertia_kg_m2: 0.018}
  - {node: 7, name: impeller, mass_kg: 25.0, polar_inertia_kg_m2: 0.45, diametral_inertia_kg_m2: 0.24}

bearings:
  # solved by tpjb at each speed from a bearing file (relative to this file), with its own options;
  # the static load comes from the rotor's weight
  - {node: 2, name: drive_end, file: ../../config/bearings/cerda-varela-santos-2012.yaml,
     physics: isothermal, viscosity_pa_s: 0.0198}
  # or coefficients stored by a sweep or the pipeline (tpjb sweep --out; relative to this file):
  #   - {node: 11, name: free_end, database: ../../results/sweep/paper.nc}
  # or given coefficients: numbers, or lists against speeds_rpm (interpolated linearly)
  - {node: 11, name: free_end, speeds_rpm: [3000, 6000, 9000],
     kxx: [2.0e7, 2.6e7, 3.0e7], kxy: 0, kyx: 0, kyy: [6.0e7, 6.5e7, 7.0e7],
     cxx: [8.0e4, 6.0e4, 5.0e4], cxy: 0, cyx: 0, cyy: [1.6e5, 1.1e5, 8.0e4]}
  # a seal: kind seal takes no static load (cross-coupled stiffness kxy = -kyx destabilises)
  - {node: 8, name: eye_seal, kind: seal, kxx: 2.0e6, kxy: 5.0e5, kyx: -5.0e5, kyy: 2.0e6,
     cxx: 1.0e3, cxy: 0, cyx: 0, cyy: 1.0e3}

unbalance:                           # entries with the same name form one case (--case NAME, or all)
  - {node: 7, name: impeller, magnitude_g_mm: 250, phase_deg: 0}
  - {node: 1, name: coupling, magnitude_g_mm: 120, phase_deg: 0}
