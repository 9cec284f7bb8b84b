# SYNTHETIC "truth" for the shipped fit example (docs/ftire-fit.md): NOT a measured tire.
# The basic data of tests/data/ftire/model_205_55R16.yaml (computed by the FTire model from known
# internal data), 2.5 bar set only, with four items changed by hand to be found by the fit:
#   modal[0].modes.in_plane_rotation.frequency      x 1.04  (40.001 -> 41.601 Hz)
#   modal[0].modes.in_plane_rotation.damping_ratio  x 1.20  (0.0500 -> 0.0600)
#   modal[0].modes.in_plane_translation.frequency   x 0.97  (79.703 -> 77.311 Hz)
#   modal[0].modes.in_plane_translation.damping_ratio x 0.85 (0.0595 -> 0.0506)
# Discretization finer than the fit's (150 segments, 10 lines, 1 mm; the tests run at 0.25 ms),
# so that the fit does not meet its own discretization. The cleat tests beside this file were
# simulated from it by scripts/make-synthetic-measurements.
# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "205/55 R16 91V"
  name: "SYNTHETIC 205/55 R16 91V: basic data computed by the FTire model (preprocessing tests)"
geometry:
  rolling_circumference: 1.93  # m
  overall_diameter: 0.632  # m
  section_width: 0.20500000000000002  # m
  rim_diameter: 0.4064  # m
  rim_width: 0.1651  # m
  tread_width: 0.16  # m
  tread_depth: 0.008  # m
  cap_base_height: 0.0025  # m
mass:
  total: 9.0  # kg
  belt_fraction: 0.72  # -
tread:
  rubber_modulus: 6e+06  # Pa
  net_to_gross: 0.7  # -
  rubber_loss_factor: 0.15  # -
friction:
  adhesion: 1.1  # -
  sliding:
    sliding_speed: [0.0, 0.5, 2.0, 10.0, 30.0]  # m/s
    mu: [1.1, 1.05, 0.95, 0.8, 0.65]  # -
modal:
  - pressure: 250000.0  # Pa
    modes:
      in_plane_rotation:
        frequency: 41.601  # Hz
        damping_ratio: 0.0600245  # -
      in_plane_translation:
        frequency: 77.3114  # Hz
        damping_ratio: 0.0506048  # -
      out_of_plane_translation:
        frequency: 44.99913828409839  # Hz
        damping_ratio: 0.04998998333340146  # -
      out_of_plane_rotation:
        frequency: 49.61799304804514  # Hz
        damping_ratio: 0.06966510310710089  # -
static:
  - pressure: 250000.0  # Pa
    flat:
      deflection: [0.005, 0.01, 0.015, 0.02, 0.025]  # m
      fz: [1277.88, 2743.43, 4402.54, 6279.31, 8375.84]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.005, 0.01, 0.015, 0.02, 0.025]  # m
      fz: [1145.93, 2275.86, 3395.76, 4508, 5618.37]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.005, 0.01, 0.015, 0.02, 0.025]  # m
      fz: [482.8530306478037, 1235.210491072366, 2266.6461088569545, 3746.5671446573397, 5434.744893066094]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.005, 0.01, 0.015, 0.02, 0.025]  # m
      fz: [252.73025295883878, 1098.954311287471, 2210.042369169544, 3709.581475078477, 5471.161863490102]  # N
operating:
  nominal_pressure: 250000.0  # Pa
  nominal_load: 4500.0  # N
  ambient_temperature: 293.15  # K
discretization:
  belt_segments: 150
  contact_lines: 10
  contact_spacing: 0.001  # m
  contact_placement: parallel
  random_seed: 1
  max_rim_rotation_per_step: 0.017453292519943295  # rad
provenance:
  tool: "model_basic_data (tests)"
  date: "2026-12-17"
  assumed: ["identification", "geometry", "mass", "tread", "friction", "modal", "static", "operating"]
  notes: "SYNTHETIC: modal and static data computed by the FTire model itself (ftire::model_basic_data) from the internal data of tests/data/ftire/hand_205_55R16.yaml moved into the preprocessing family (tests/test_preprocess.cpp, family_truth); a tire whose basic data the model reproduces exactly."

---
# Preprocessed internal data, written by preprocessing: current while
# basic_data_sha256 is the SHA-256 of the first document's bytes and the preprocessing
# version matches. Values are SI; their meaning is documented by the model.
preprocessed:
  basic_data_sha256: "7729731a5cf9212027c1fac7fb863e8aa3d8ddd7055f82e6a8a63ef135b904d3"
  preprocessing_version: "1"
  hand_parameterized: false
  internal:
    belt_radius_m: 0.304
    belt_width_m: 0.1504
    belt_pressure_width_m: 0.07996948385989618
    belt_pressure_width_pressure_sensitivity: 0.0
    belt_mass_kg: 6.4799999999999995
    belt_reference_pressure_pa: 250000.0
    belt_radial_stiffness_n_m2: 1379358.281656436
    belt_radial_stiffness_quadratic_n_m3: 5479425.06852388
    belt_radial_stiffness_cubic_n_m4: 0.0
    belt_radial_damping_n_s_m2: 229.28913840543626
    belt_radial_maxwell_stiffness_n_m2: 68967.9140828218
    belt_radial_maxwell_damping_n_s_m2: 137.93582816564358
    belt_radial_friction_stiffness_n_m2: 2.2544718276702235e-12
    belt_radial_friction_force_n_m: 2.2544718276702234e-15
    belt_radial_pressure_sensitivity: 0.5
    belt_radial_damping_pressure_sensitivity: 0.0
    belt_radial_friction_stiffness_pressure_sensitivity: 0.5
    belt_radial_stiffness_quadratic_pressure_sensitivity: 0.5
    belt_radial_friction_force_pressure_sensitivity: 0.0
    belt_tangential_stiffness_n_m2: 231786.870143318
    belt_tangential_stiffness_quadratic_n_m3: 0.0
    belt_tangential_stiffness_cubic_n_m4: 0.0
    belt_tangential_damping_n_s_m2: 106.45443009707922
    belt_tangential_maxwell_stiffness_n_m2: 0.0
    belt_tangential_maxwell_damping_n_s_m2: 0.0
    belt_tangential_friction_stiffness_n_m2: 0.0
    belt_tangential_friction_force_n_m: 0.0
    belt_tangential_pressure_sensitivity: 0.5
    belt_tangential_damping_pressure_sensitivity: 0.0
    belt_tangential_friction_stiffness_pressure_sensitivity: 0.5
    belt_tangential_stiffness_quadratic_pressure_sensitivity: 0.5
    belt_tangential_friction_force_pressure_sensitivity: 0.0
    belt_lateral_stiffness_n_m2: 271200.0000112433
    belt_lateral_stiffness_quadratic_n_m3: 0.0
    belt_lateral_stiffness_cubic_n_m4: 0.0
    belt_lateral_damping_n_s_m2: 95.90000000110346
    belt_lateral_maxwell_stiffness_n_m2: 0.0
    belt_lateral_maxwell_damping_n_s_m2: 0.0
    belt_lateral_friction_stiffness_n_m2: 0.0
    belt_lateral_friction_force_n_m: 0.0
    belt_lateral_pressure_sensitivity: 0.5
    belt_lateral_damping_pressure_sensitivity: 0.0
    belt_lateral_friction_stiffness_pressure_sensitivity: 0.5
    belt_lateral_stiffness_quadratic_pressure_sensitivity: 0.5
    belt_lateral_friction_force_pressure_sensitivity: 0.0
    belt_torsion_to_rim_stiffness_n_rad: 0.0
    belt_torsion_to_rim_damping_n_s_rad: 4.411198709201109
    belt_torsion_to_rim_pressure_sensitivity: 0.5
    belt_torsion_to_rim_damping_pressure_sensitivity: 0.0
    belt_bending_to_rim_stiffness_n_rad: 391.01550992850207
    belt_bending_to_rim_damping_n_s_rad: 0.0
    belt_bending_to_rim_pressure_sensitivity: 0.0
    belt_bending_to_rim_damping_pressure_sensitivity: 0.0
    belt_extension_stiffness_n: 3008000.0
    belt_extension_pressure_sensitivity: 0.0
    belt_in_plane_bending_stiffness_n_m2: 5.870052484296748
    belt_in_plane_bending_pressure_sensitivity: 0.0
    belt_out_of_plane_bending_stiffness_n_m2: 806.4170818370375
    belt_out_of_plane_bending_pressure_sensitivity: 0.0
    belt_torsion_stiffness_n_m2: 41.61171138779122
    belt_torsion_pressure_sensitivity: 0.0
