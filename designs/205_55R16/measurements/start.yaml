# SYNTHETIC start data for the shipped fit example (docs/ftire-fit.md): the unchanged basic
# data of tests/data/ftire/model_205_55R16.yaml (2.5 bar set only) at the fit's discretization
# (100 segments, 10 contact lines, 2 mm spacing: at 80 / 5 / 4 mm the cleat forces differ from
# the finer measurement's by 40 % of their spread even at the true values). truth.yaml differs
# in four modal items.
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
        frequency: 40.001  # Hz
        damping_ratio: 0.0500204  # -
      in_plane_translation:
        frequency: 79.7025  # Hz
        damping_ratio: 0.059535  # -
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
  belt_segments: 100
  contact_lines: 10
  contact_spacing: 0.002  # m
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
  basic_data_sha256: "26cefa673b22d4364a095259a1058ac6965081f3047353ea102080d68ea66344"
  preprocessing_version: "1"
  hand_parameterized: false
  internal:
    belt_radius_m: 0.304
    belt_width_m: 0.1504
    belt_pressure_width_m: 0.08000001821519723
    belt_pressure_width_pressure_sensitivity: 0.0
    belt_mass_kg: 6.4799999999999995
    belt_reference_pressure_pa: 250000.0
    belt_radial_stiffness_n_m2: 1350716.4602548943
    belt_radial_stiffness_quadratic_n_m3: 6762431.335595746
    belt_radial_stiffness_cubic_n_m4: 0.0
    belt_radial_damping_n_s_m2: 323.9999892344801
    belt_radial_maxwell_stiffness_n_m2: 67535.82301274472
    belt_radial_maxwell_damping_n_s_m2: 135.07164602548943
    belt_radial_friction_stiffness_n_m2: 149283.8363614167
    belt_radial_friction_force_n_m: 149.28383636141672
    belt_radial_pressure_sensitivity: 0.5
    belt_radial_damping_pressure_sensitivity: 0.0
    belt_radial_friction_stiffness_pressure_sensitivity: 0.5
    belt_radial_stiffness_quadratic_pressure_sensitivity: 0.5
    belt_radial_friction_force_pressure_sensitivity: 0.0
    belt_tangential_stiffness_n_m2: 214300.4029929817
    belt_tangential_stiffness_quadratic_n_m3: 0.0
    belt_tangential_stiffness_cubic_n_m4: 0.0
    belt_tangential_damping_n_s_m2: 85.30007771193927
    belt_tangential_maxwell_stiffness_n_m2: 0.0
    belt_tangential_maxwell_damping_n_s_m2: 0.0
    belt_tangential_friction_stiffness_n_m2: 0.0
    belt_tangential_friction_force_n_m: 0.0
    belt_tangential_pressure_sensitivity: 0.5
    belt_tangential_damping_pressure_sensitivity: 0.0
    belt_tangential_friction_stiffness_pressure_sensitivity: 0.5
    belt_tangential_stiffness_quadratic_pressure_sensitivity: 0.5
    belt_tangential_friction_force_pressure_sensitivity: 0.0
    belt_lateral_stiffness_n_m2: 271199.9999982391
    belt_lateral_stiffness_quadratic_n_m3: 0.0
    belt_lateral_stiffness_cubic_n_m4: 0.0
    belt_lateral_damping_n_s_m2: 95.90000000055173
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
    belt_torsion_to_rim_damping_n_s_rad: 4.409982851418723
    belt_torsion_to_rim_pressure_sensitivity: 0.5
    belt_torsion_to_rim_damping_pressure_sensitivity: 0.0
    belt_bending_to_rim_stiffness_n_rad: 376.3767218455555
    belt_bending_to_rim_damping_n_s_rad: 0.0
    belt_bending_to_rim_pressure_sensitivity: 0.0
    belt_bending_to_rim_damping_pressure_sensitivity: 0.0
    belt_extension_stiffness_n: 3008000.0
    belt_extension_pressure_sensitivity: 0.0
    belt_in_plane_bending_stiffness_n_m2: 5.988398524205044
    belt_in_plane_bending_pressure_sensitivity: 0.0
    belt_out_of_plane_bending_stiffness_n_m2: 806.4170818370375
    belt_out_of_plane_bending_pressure_sensitivity: 0.0
    belt_torsion_stiffness_n_m2: 39.97588135481861
    belt_torsion_pressure_sensitivity: 0.0
