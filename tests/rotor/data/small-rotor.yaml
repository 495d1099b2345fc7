# Small test rotor: a 1 m steel shaft, 10 elements, a central disk, two bearings with
# speed-tabulated coefficients and a seal with constant ones. Numbers are made up, round and
# plausible (bearing stiffness ~ 1e8 N/m, damping ~ 1e5 N s/m); used by the CLI and loader tests.
name: small-test-rotor
speed_range_rpm: [3000, 6000]
probe_node: 6
materials:
  steel: {youngs_modulus_gpa: 210, shear_modulus_gpa: 81, density_kg_m3: 7850}
  soft:  {youngs_modulus_gpa: 2.1, shear_modulus_gpa: 0.81, density_kg_m3: 7850}
shaft:
  - {node: 1, length_mm: 100, outer_diameter_mm: 80, inner_diameter_mm: 0, material: steel}
  - {node: 2, length_mm: 100, outer_diameter_mm: 80, material: steel}
  - {node: 3, length_mm: 100, outer_diameter_mm: 80, material: steel}
  - {node: 4, length_mm: 100, outer_diameter_mm: 80, material: steel}
  - {node: 5, length_mm: 100, outer_diameter_mm: 80, material: steel}
  - {node: 5, length_mm: 100, outer_diameter_mm: 100, inner_diameter_mm: 80, material: soft}   # sleeve
  - {node: 6, length_mm: 100, outer_diameter_mm: 80, material: steel}
  - {node: 7, length_mm: 100, outer_diameter_mm: 80, material: steel}
  - {node: 8, length_mm: 100, outer_diameter_mm: 80, material: steel}
  - {node: 9, length_mm: 100, outer_diameter_mm: 80, material: steel}
  - {node: 10, length_mm: 100, outer_diameter_mm: 80, material: steel}
disks:
  - {node: 6, mass_kg: 40, polar_inertia_kg_m2: 0.8, diametral_inertia_kg_m2: 0.4, name: wheel}
bearings:
  - {node: 2, name: b1, speeds_rpm: [1000, 5000, 10000],
     kxx: [5.0e7, 8.0e7, 1.0e8], kxy: [1.0e6, 4.0e6, 8.0e6], kyx: [-1.0e6, -4.0e6, -8.0e6],
     kyy: [6.0e7, 9.0e7, 1.2e8], cxx: 1.0e5, cxy: 0, cyx: 0, cyy: 1.2e5}
  - {node: 10, name: b2, speeds_rpm: [1000, 5000, 10000],
     kxx: [5.0e7, 8.0e7, 1.0e8], kxy: [1.0e6, 4.0e6, 8.0e6], kyx: [-1.0e6, -4.0e6, -8.0e6],
     kyy: [6.0e7, 9.0e7, 1.2e8], cxx: 1.0e5, cxy: 0, cyx: 0, cyy: 1.2e5}
  - {node: 4, name: seal, kind: seal, kxx: 1.0e6, kxy: 2.0e5, kyx: -2.0e5, kyy: 1.0e6,
     cxx: 1.0e3, cxy: 0, cyx: 0, cyy: 1.0e3}
unbalance:
  - {node: 6, magnitude_g_mm: 500, phase_deg: 0, name: wheel}
  - {node: 11, magnitude_g_mm: 100, phase_deg: 90, name: ends}
  - {node: 1, magnitude_g_mm: 100, phase_deg: 0, name: ends}
