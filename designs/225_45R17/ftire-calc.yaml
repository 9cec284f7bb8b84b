# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "225/45 R17 91W"
  name: "generic 225/45 R17 91W ultra-high-performance tire built from the passenger_car template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 1.9595857097433325  # m
  overall_diameter: 0.6344  # m
  section_width: 0.22560074672171238  # m
  rim_diameter: 0.431  # m
  rim_width: 0.1905  # m
  tread_width: 0.185  # m
  tread_depth:
    y: [-0.0925, -0.07, 0.0, 0.07, 0.0925]  # m
    depth: [0.0075, 0.008, 0.008, 0.008, 0.0075]  # m
  cap_base_height: 0.002  # m
  belt_profile:
    y: [-0.0925, -0.06937499999999999, -0.04625, -0.023125, 0.0, 0.023125, 0.04625, 0.06937499999999999, 0.0925]  # m
    drop: [0.006877034367478552, 0.00266021583935494, 0.001478224659634042, 0.0005471889955616649, 0.0, 0.0005471889955616649, 0.001478224659634042, 0.00266021583935494, 0.006877034367478552]  # m
mass:
  total: 9.554727213894955  # kg
  belt_fraction: 0.7  # -
tread:
  rubber_modulus: 6e+06  # Pa
  net_to_gross: 0.72  # -
  rubber_loss_factor: 0.2  # -
friction:
  adhesion: 1.0  # -
  sliding:
    sliding_speed: [0.0, 1.0, 10.0, 30.0]  # m/s
    mu: [1.0, 0.95, 0.85, 0.7]  # -
modal:
  - pressure: 260000.0  # Pa
    modes:
      out_of_plane_translation:
        frequency: 45.204977214275424  # Hz
        damping_ratio: 0.03146925483020752  # -
      in_plane_rotation:
        frequency: 51.46015595797881  # Hz
        damping_ratio: 0.036110883086651335  # -
      out_of_plane_rotation:
        frequency: 51.470256224731756  # Hz
        damping_ratio: 0.035147026895842794  # -
      in_plane_translation:
        frequency: 77.59784740594922  # Hz
        damping_ratio: 0.030265469902607076  # -
      out_of_plane_bending_2:
        frequency: 93.53338786270203  # Hz
        damping_ratio: 0.026834038054307653  # -
      in_plane_bending_2:
        frequency: 100.49020782424684  # Hz
        damping_ratio: 0.02050204342761954  # -
      in_plane_bending_3:
        frequency: 124.12755533705067  # Hz
        damping_ratio: 0.01546288394318813  # -
      out_of_plane_bending_3:
        frequency: 134.01847849836005  # Hz
        damping_ratio: 0.022515935063302378  # -
      in_plane_bending_4:
        frequency: 148.68623128802935  # Hz
        damping_ratio: 0.014035600128672695  # -
      out_of_plane_bending_4:
        frequency: 159.57050932993687  # Hz
        damping_ratio: 0.02162261517702509  # -
      in_plane_bending_5:
        frequency: 172.40640786415557  # Hz
        damping_ratio: 0.015056638370247608  # -
      out_of_plane_bending_5:
        frequency: 178.59022127759488  # Hz
        damping_ratio: 0.02276527222072238  # -
      in_plane_bending_6:
        frequency: 193.90083728851044  # Hz
        damping_ratio: 0.01891801262816806  # -
      out_of_plane_bending_6:
        frequency: 195.1305092811683  # Hz
        damping_ratio: 0.025448508310694364  # -
      out_of_plane_bending_7:
        frequency: 210.91325945337653  # Hz
        damping_ratio: 0.029388076675976316  # -
      in_plane_bending_7:
        frequency: 212.27287213241934  # Hz
        damping_ratio: 0.025773370356741897  # -
  - pressure: 210000.0  # Pa
    modes:
      out_of_plane_translation:
        frequency: 42.66834399048102  # Hz
        damping_ratio: 0.03258954422766392  # -
      out_of_plane_rotation:
        frequency: 48.92733989389966  # Hz
        damping_ratio: 0.037282215969416076  # -
      in_plane_rotation:
        frequency: 49.204803774694334  # Hz
        damping_ratio: 0.03906611342928737  # -
      in_plane_translation:
        frequency: 73.79609518703076  # Hz
        damping_ratio: 0.03294742903751567  # -
      out_of_plane_bending_2:
        frequency: 88.15460742124516  # Hz
        damping_ratio: 0.029718601176146702  # -
      in_plane_bending_2:
        frequency: 93.89532739109109  # Hz
        damping_ratio: 0.023082598669261458  # -
      in_plane_bending_3:
        frequency: 114.74323200879542  # Hz
        damping_ratio: 0.017750503323115088  # -
      out_of_plane_bending_3:
        frequency: 125.1133178200651  # Hz
        damping_ratio: 0.02537899092694661  # -
      in_plane_bending_4:
        frequency: 136.821364571018  # Hz
        damping_ratio: 0.016241373157534923  # -
      out_of_plane_bending_4:
        frequency: 148.3332498696503  # Hz
        damping_ratio: 0.02454671716031405  # -
      in_plane_bending_5:
        frequency: 158.5908558615104  # Hz
        damping_ratio: 0.017250696354100738  # -
      out_of_plane_bending_5:
        frequency: 165.94091061423106  # Hz
        damping_ratio: 0.025814443527310754  # -
      in_plane_bending_6:
        frequency: 179.07727359863497  # Hz
        damping_ratio: 0.02085503773535738  # -
      out_of_plane_bending_6:
        frequency: 181.79232254821156  # Hz
        damping_ratio: 0.02860756948345223  # -
      out_of_plane_bending_7:
        frequency: 197.5394089021719  # Hz
        damping_ratio: 0.03253912230486738  # -
      in_plane_bending_7:
        frequency: 197.78192621129247  # Hz
        damping_ratio: 0.02729186998844616  # -
static:
  - pressure: 260000.0  # Pa
    flat:
      deflection: [0.0035180393302675244, 0.009277022077321093, 0.013278070123224593, 0.016923230756569388, 0.02064971947568471, 0.024035076174024787]  # m
      fz: [787.9753237400168, 2494.6519210474203, 3765.1185626967526, 4905.615107034503, 6110.119357924032, 7237.520083697732]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0035180393302675244, 0.007429400759788547, 0.010354425704445457, 0.013216259352254168, 0.01635190281014911, 0.019835692519346495]  # m
      fz: [735.6295863037853, 1760.197722104356, 2539.017317355624, 3255.322561980798, 4027.0083024498263, 4824.9771379402955]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0035180393302675244, 0.009023515709390032, 0.013598652340646528, 0.018460976012589937, 0.023134117433226797, 0.030623774430946514]  # m
      fz: [546.7646789211706, 1536.1665458085022, 2321.40701556763, 3178.1609429702316, 3926.737822156869, 4824.953467651132]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0033210591270569586, 0.016251246657001884, 0.02024320467964244, 0.02350697277792554, 0.026529042598562327, 0.02926438374970698]  # m
      fz: [353.61864549910064, 3433.756247192161, 4535.410198218136, 5482.883544593591, 6410.862569159595, 7237.492158001278]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0033210591270569586, 0.012723297733151366, 0.016368530040395568, 0.019669856436275338, 0.02286534751143508, 0.02606892306199356]  # m
      fz: [318.3666456628614, 2085.1241648967903, 2822.2507434971326, 3504.413197705653, 4173.406179642221, 4824.979856684478]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.0035180393302675244, 0.009277022077321093, 0.013278070123224593, 0.016923230756569388, 0.02064971947568471, 0.024035076174024787]  # m
        fz: [787.9753237400168, 2494.6519210474203, 3765.1185626967526, 4905.615107034503, 6110.119357924032, 7237.520083697732]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.0035180393302675244, 0.009277022077321093, 0.013278070123224593, 0.016923230756569388, 0.02064971947568471, 0.024035076174024787]  # m
        fz: [827.3740899270177, 2619.3845170997915, 3953.3744908315903, 5150.895862386228, 6415.625325820233, 7599.396087882619]  # N
    lateral_stiffness: 214179.32712765335  # N/m
    longitudinal_stiffness: 412884.62535246444  # N/m
    torsional_stiffness: 5588.616807897318  # N m/rad
    footprint:
      length: 0.12146074644042268  # m
      width: 0.17024841353480638  # m
  - pressure: 210000.0  # Pa
    flat:
      deflection: [0.003513014786610457, 0.010156474844893846, 0.014797460384289886, 0.01912315108434898, 0.023440574776165075, 0.027485508712689715]  # m
      fz: [692.2196138007823, 2417.2410358261077, 3687.003719461927, 4872.012292573866, 6102.862668128418, 7237.49988329549]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003513014786610457, 0.008030749239450853, 0.011445114172890456, 0.014944370659483478, 0.018770398746948375, 0.023518567075574027]  # m
      fz: [649.394666038181, 1687.3079826734834, 2457.3713886965793, 3200.327848390656, 3963.002094237791, 4824.946155422838]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003513014786610457, 0.009635016194281377, 0.015054320134164747, 0.0206542375682718, 0.028291199061531783, 0.033251191167824865]  # m
      fz: [496.74077613472946, 1449.919022194402, 2273.1128356969207, 2957.7188848613782, 4022.001928654207, 4825.003511804652]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0033207947501065114, 0.018058428892119633, 0.02268696032361368, 0.026438462359478557, 0.029757746091630635, 0.03293859970892927]  # m
      fz: [312.0968040575228, 3381.5300909850907, 4505.211746893006, 5491.748453306166, 6358.685781240248, 7237.501887059023]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0033207947501065114, 0.014151421140595538, 0.018399452405662757, 0.022352910057208963, 0.0261132141755315, 0.03005383356299903]  # m
      fz: [278.7844086621727, 2048.5001985451627, 2780.7054376963106, 3485.079288963068, 4131.892493862298, 4824.992327903771]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.003513014786610457, 0.010156474844893846, 0.014797460384289886, 0.01912315108434898, 0.023440574776165075, 0.027485508712689715]  # m
        fz: [692.2196138007823, 2417.2410358261077, 3687.003719461927, 4872.012292573866, 6102.862668128418, 7237.49988329549]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.003513014786610457, 0.010156474844893846, 0.014797460384289886, 0.01912315108434898, 0.023440574776165075, 0.027485508712689715]  # m
        fz: [726.8305944908215, 2538.103087617413, 3871.3539054350235, 5115.61290720256, 6408.005801534839, 7599.3748774602645]  # N
    lateral_stiffness: 194268.54273556056  # N/m
    longitudinal_stiffness: 389232.74911561765  # N/m
    torsional_stiffness: 6225.888687852045  # N m/rad
    footprint:
      length: 0.12125893316109249  # m
      width: 0.18469420060528355  # m
operating:
  nominal_pressure: 260000.0  # Pa
  nominal_load: 4825.0  # N
  ambient_temperature: 293.15  # K
discretization:
  belt_segments: 100
  contact_lines: 20
  contact_spacing: 0.002  # m
  contact_placement: parallel
  random_seed: 1
  max_rim_rotation_per_step: 0.017453292519943295  # rad
provenance:
  tool: "fetire-calc run"
  version: "0.1.0"
  date: "2026-12-18"
  inputs:
    - path: "designs/225_45R17/design.yaml"
      sha256: "7dc78856715418824719c230e9f33f5c5c02b602710562fa1f87011ebaa7396a"
    - path: "templates/passenger_car.yaml"
      sha256: "b43e66f364c4193d354e80be4ff9d1d4cd7876c3a1bb131e872802abe7ef0039"
  assumed: ["geometry.rolling_circumference", "mass.belt_fraction", "friction.adhesion", "friction.sliding", "static[0].rolling", "static[1].rolling"]
  notes: "Computed by the FTire/calc cycle from the FE tire (FETire) of the design: mesh 72 x 25, 13608 DOF, at 2.6 bar and 2.1 bar. Computed: mass.total (FE mesh), modal (FETire/modal, named modes, modal strain energy damping), static flat, cleat_transversal, cleat_longitudinal, camber_flat, camber_cleat (FETire/static, load control), lateral/longitudinal/torsional stiffness (secant over the tangential travel at the nominal load, mu = 3), footprint (node extents at the nominal load). From the design: geometry, rim, tread, operating. Assumed (not computed): rolling_circumference = 2 pi (R_free - d_nom / 3); belt profile flat; belt_fraction 0.7; friction tables (mu 1.0 as the FE vertical cases); rolling curves = the static flat curve x 1.00 at 10 km/h and x 1.05 at 100 km/h."
---
# Preprocessed internal data, written by preprocessing: current while
# basic_data_sha256 is the SHA-256 of the first document's bytes and the preprocessing
# version matches. Values are SI; their meaning is documented by the model.
preprocessed:
  basic_data_sha256: "eb489fbef64eea83f4396cfb8700951ece2d45d7d63d0f9c3c03065ff07399d5"
  preprocessing_version: "1"
  hand_parameterized: false
  internal:
    belt_radius_m: 0.30569999999999997
    belt_width_m: 0.1739
    belt_pressure_width_m: 0.1102810764685429
    belt_pressure_width_pressure_sensitivity: -0.8576067271226955
    belt_mass_kg: 6.688309049726468
    belt_reference_pressure_pa: 260000.0
    belt_radial_stiffness_n_m2: 138949.11904778448
    belt_radial_stiffness_quadratic_n_m3: 23115776.74304946
    belt_radial_stiffness_cubic_n_m4: 0.0
    belt_radial_damping_n_s_m2: 124.76339433779016
    belt_radial_maxwell_stiffness_n_m2: 6947.455952389224
    belt_radial_maxwell_damping_n_s_m2: 13.894911904778448
    belt_radial_friction_stiffness_n_m2: 1158374.0954409672
    belt_radial_friction_force_n_m: 1158.3740954409673
    belt_radial_pressure_sensitivity: 5.15583079697477
    belt_radial_damping_pressure_sensitivity: -0.18395442357244332
    belt_radial_friction_stiffness_pressure_sensitivity: -0.04302071243650874
    belt_radial_stiffness_quadratic_pressure_sensitivity: -0.07482074048578005
    belt_radial_friction_force_pressure_sensitivity: -0.04302071243650758
    belt_tangential_stiffness_n_m2: 364034.8471002353
    belt_tangential_stiffness_quadratic_n_m3: 0.0
    belt_tangential_stiffness_cubic_n_m4: 0.0
    belt_tangential_damping_n_s_m2: 81.31302102407595
    belt_tangential_maxwell_stiffness_n_m2: 0.0
    belt_tangential_maxwell_damping_n_s_m2: 0.0
    belt_tangential_friction_stiffness_n_m2: 0.0
    belt_tangential_friction_force_n_m: 0.0
    belt_tangential_pressure_sensitivity: 0.4458141412538884
    belt_tangential_damping_pressure_sensitivity: -0.17900375329082696
    belt_tangential_friction_stiffness_pressure_sensitivity: 0.4458141412538884
    belt_tangential_stiffness_quadratic_pressure_sensitivity: 0.4458141412538884
    belt_tangential_friction_force_pressure_sensitivity: 0.0
    belt_lateral_stiffness_n_m2: 280913.92737070844
    belt_lateral_stiffness_quadratic_n_m3: 0.0
    belt_lateral_stiffness_cubic_n_m4: 0.0
    belt_lateral_damping_n_s_m2: 62.24774216026825
    belt_lateral_maxwell_stiffness_n_m2: 0.0
    belt_lateral_maxwell_damping_n_s_m2: 0.0
    belt_lateral_friction_stiffness_n_m2: 0.0
    belt_lateral_friction_force_n_m: 0.0
    belt_lateral_pressure_sensitivity: 0.5672121848669524
    belt_lateral_damping_pressure_sensitivity: 0.11706326572845202
    belt_lateral_friction_stiffness_pressure_sensitivity: 0.5672121848669524
    belt_lateral_stiffness_quadratic_pressure_sensitivity: 0.5672121848669524
    belt_lateral_friction_force_pressure_sensitivity: 0.0
    belt_torsion_to_rim_stiffness_n_rad: 0.0
    belt_torsion_to_rim_damping_n_s_rad: 1.590053561092153
    belt_torsion_to_rim_pressure_sensitivity: 0.0
    belt_torsion_to_rim_damping_pressure_sensitivity: -0.6436058018861492
    belt_bending_to_rim_stiffness_n_rad: 1002.2042055142169
    belt_bending_to_rim_damping_n_s_rad: 0.0
    belt_bending_to_rim_pressure_sensitivity: 1.4278967337447674
    belt_bending_to_rim_damping_pressure_sensitivity: 0.0
    belt_extension_stiffness_n: 3478000.0
    belt_extension_pressure_sensitivity: 0.0
    belt_in_plane_bending_stiffness_n_m2: 165.66133975757623
    belt_in_plane_bending_pressure_sensitivity: 1.1133255547993721
    belt_out_of_plane_bending_stiffness_n_m2: 1246.5650770962964
    belt_out_of_plane_bending_pressure_sensitivity: -0.0
    belt_torsion_stiffness_n_m2: 137.98281406353848
    belt_torsion_pressure_sensitivity: -1.6268197100563406
