# SYNTHETIC start data for the shipped fit example (docs/ftire-fit.md): NOT a measured tire.
# How the basic data was made (2026-12-18): the internal data that preprocessing derived from
# tests/data/ftire/model_205_55R16.yaml (2.5 bar) at 100 segments / 2 mm, evaluated by the
# model's own analyses (ftire-sim info on it, hand-set) at 150 segments, 10 lines, 1 mm, 8
# contact subpoints: every modal and static item below is what that model computes.
# Here at the fit's discretization (100 segments, 10 lines, 2 mm, 8 contact subpoints).
# measurements/truth.yaml differs in four modal items.
# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "205/55 R16 91V"
  name: "SYNTHETIC 205/55 R16 91V: basic data computed by the FTire model (fit example)"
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
        frequency: 40.00100000094394  # Hz
        damping_ratio: 0.050020399998907436  # -
      in_plane_translation:
        frequency: 79.70269002516265  # Hz
        damping_ratio: 0.05953530126445889  # -
      out_of_plane_translation:
        frequency: 44.999138283062834  # Hz
        damping_ratio: 0.049989983334839456  # -
      out_of_plane_rotation:
        frequency: 49.619763967169455  # Hz
        damping_ratio: 0.06966254750894178  # -
static:
  - pressure: 250000.0  # Pa
    flat:
      deflection: [0.005, 0.01, 0.015, 0.02, 0.025]  # m
      fz: [1283.2463431100002, 2749.3827992448964, 4409.327032915489, 6286.620151852884, 8380.704474289414]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.005, 0.01, 0.015, 0.02, 0.025]  # m
      fz: [1160.0600091429135, 2313.6551971790577, 3466.217613110208, 4619.745080310498, 5780.242645687779]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.005, 0.01, 0.015, 0.02, 0.025]  # m
      fz: [453.6046887405022, 1171.6508748082501, 2126.242866471918, 3549.992685632137, 5184.083209128013]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.005, 0.01, 0.015, 0.02, 0.025]  # m
      fz: [253.07539126716324, 1102.4218784396244, 2213.712935760494, 3714.691344709377, 5478.479125950068]  # N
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
  contact_subpoints: 8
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
  basic_data_sha256: "a28c2aedae8bb66bbb6912175a7b2c95b54f9b7d258aa9d9cf886e28d6b1cb18"
  preprocessing_version: "1"
  hand_parameterized: false
  internal:
    belt_radius_m: 0.304
    belt_width_m: 0.1504
    belt_pressure_width_m: 0.08002946393504987
    belt_pressure_width_pressure_sensitivity: 0.0
    belt_mass_kg: 6.4799999999999995
    belt_reference_pressure_pa: 250000.0
    belt_radial_stiffness_n_m2: 1345203.849157784
    belt_radial_stiffness_quadratic_n_m3: 6943686.577188885
    belt_radial_stiffness_cubic_n_m4: 0.0
    belt_radial_damping_n_s_m2: 324.0030874094364
    belt_radial_maxwell_stiffness_n_m2: 67260.19245788919
    belt_radial_maxwell_damping_n_s_m2: 134.52038491577838
    belt_radial_friction_stiffness_n_m2: 154804.71036997857
    belt_radial_friction_force_n_m: 154.80471036997858
    belt_radial_pressure_sensitivity: 0.5
    belt_radial_damping_pressure_sensitivity: 0.0
    belt_radial_friction_stiffness_pressure_sensitivity: 0.5
    belt_radial_stiffness_quadratic_pressure_sensitivity: 0.5
    belt_radial_friction_force_pressure_sensitivity: 0.0
    belt_tangential_stiffness_n_m2: 214300.4030031547
    belt_tangential_stiffness_quadratic_n_m3: 0.0
    belt_tangential_stiffness_cubic_n_m4: 0.0
    belt_tangential_damping_n_s_m2: 85.30007771193925
    belt_tangential_maxwell_stiffness_n_m2: 0.0
    belt_tangential_maxwell_damping_n_s_m2: 0.0
    belt_tangential_friction_stiffness_n_m2: 0.0
    belt_tangential_friction_force_n_m: 0.0
    belt_tangential_pressure_sensitivity: 0.5
    belt_tangential_damping_pressure_sensitivity: 0.0
    belt_tangential_friction_stiffness_pressure_sensitivity: 0.5
    belt_tangential_stiffness_quadratic_pressure_sensitivity: 0.5
    belt_tangential_friction_force_pressure_sensitivity: 0.0
    belt_lateral_stiffness_n_m2: 271199.9999880145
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
    belt_torsion_to_rim_damping_n_s_rad: 4.409802542121021
    belt_torsion_to_rim_pressure_sensitivity: 0.5
    belt_torsion_to_rim_damping_pressure_sensitivity: 0.0
    belt_bending_to_rim_stiffness_n_rad: 371.8459176767443
    belt_bending_to_rim_damping_n_s_rad: 0.0
    belt_bending_to_rim_pressure_sensitivity: 0.0
    belt_bending_to_rim_damping_pressure_sensitivity: 0.0
    belt_extension_stiffness_n: 3008000.0
    belt_extension_pressure_sensitivity: 0.0
    belt_in_plane_bending_stiffness_n_m2: 6.29976030038145
    belt_in_plane_bending_pressure_sensitivity: 0.0
    belt_out_of_plane_bending_stiffness_n_m2: 806.4170818370375
    belt_out_of_plane_bending_pressure_sensitivity: 0.0
    belt_torsion_stiffness_n_m2: 39.799691597722095
    belt_torsion_pressure_sensitivity: 0.0
