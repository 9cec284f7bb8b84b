# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "205/55 R16 91V"
  name: "generic 205/55 R16 91V summer tire built from the passenger_car template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 1.946339502300603  # m
  overall_diameter: 0.632  # m
  section_width: 0.20593488699140727  # m
  rim_diameter: 0.4056  # m
  rim_width: 0.1651  # m
  tread_width: 0.162  # m
  tread_depth:
    y: [-0.081, -0.06, 0.0, 0.06, 0.081]  # m
    depth: [0.0075, 0.008, 0.008, 0.008, 0.0075]  # m
  cap_base_height: 0.002  # m
  belt_profile:
    y: [-0.081, -0.06075, -0.0405, -0.02025, 0.0, 0.02025, 0.0405, 0.06075, 0.081]  # m
    drop: [0.005994663541813272, 0.002204185019117455, 0.0013438021175221082, 0.0005328983339115134, 0.0, 0.0005328983339115134, 0.0013438021175221082, 0.002204185019117455, 0.005994663541813272]  # m
mass:
  total: 9.013722111891592  # kg
  belt_fraction: 0.7  # -
tread:
  rubber_modulus: 6e+06  # Pa
  net_to_gross: 0.7  # -
  rubber_loss_factor: 0.2  # -
friction:
  adhesion: 1.0  # -
  sliding:
    sliding_speed: [0.0, 1.0, 10.0, 30.0]  # m/s
    mu: [1.0, 0.95, 0.85, 0.7]  # -
modal:
  - pressure: 250000.0  # Pa
    modes:
      out_of_plane_translation:
        frequency: 37.97272539938516  # Hz
        damping_ratio: 0.019201784207529438  # -
      out_of_plane_rotation:
        frequency: 41.53341231507458  # Hz
        damping_ratio: 0.02425104966245153  # -
      in_plane_rotation:
        frequency: 49.02227615828927  # Hz
        damping_ratio: 0.03522941769763263  # -
      in_plane_translation:
        frequency: 74.43258724741763  # Hz
        damping_ratio: 0.023340500520389905  # -
      out_of_plane_bending_2:
        frequency: 82.23203009000153  # Hz
        damping_ratio: 0.020322303742120715  # -
      in_plane_bending_2:
        frequency: 97.33145697621494  # Hz
        damping_ratio: 0.015360838028758211  # -
      in_plane_bending_3:
        frequency: 119.15246427635698  # Hz
        damping_ratio: 0.01196415617019425  # -
      out_of_plane_bending_3:
        frequency: 122.41846520925722  # Hz
        damping_ratio: 0.017293311813301324  # -
      in_plane_bending_4:
        frequency: 140.491838473016  # Hz
        damping_ratio: 0.01136367315357152  # -
      out_of_plane_bending_4:
        frequency: 145.9547126849452  # Hz
        damping_ratio: 0.016853933414483234  # -
      in_plane_bending_5:
        frequency: 159.3495259580684  # Hz
        damping_ratio: 0.01325714995289576  # -
      out_of_plane_bending_5:
        frequency: 160.91921089615815  # Hz
        damping_ratio: 0.018705787405526208  # -
      out_of_plane_bending_6:
        frequency: 171.42802693908698  # Hz
        damping_ratio: 0.02321492167001137  # -
      in_plane_bending_6:
        frequency: 173.6316652939262  # Hz
        damping_ratio: 0.018755075269476906  # -
      out_of_plane_bending_7:
        frequency: 179.04871253615624  # Hz
        damping_ratio: 0.03135158311465522  # -
      in_plane_bending_7:
        frequency: 182.40677717051028  # Hz
        damping_ratio: 0.028967034690943746  # -
  - pressure: 2e+05  # Pa
    modes:
      out_of_plane_translation:
        frequency: 35.372104247303994  # Hz
        damping_ratio: 0.01959419487027134  # -
      out_of_plane_rotation:
        frequency: 38.821584455672294  # Hz
        damping_ratio: 0.02633341819134006  # -
      in_plane_rotation:
        frequency: 46.729218561502826  # Hz
        damping_ratio: 0.03827751934817075  # -
      in_plane_translation:
        frequency: 70.03531010099493  # Hz
        damping_ratio: 0.025551735766364443  # -
      out_of_plane_bending_2:
        frequency: 76.78285768542943  # Hz
        damping_ratio: 0.022517508744588445  # -
      in_plane_bending_2:
        frequency: 90.23008973457377  # Hz
        damping_ratio: 0.017199979483684964  # -
      in_plane_bending_3:
        frequency: 109.53095383469486  # Hz
        damping_ratio: 0.013595138420522892  # -
      out_of_plane_bending_3:
        frequency: 113.61489336833326  # Hz
        damping_ratio: 0.019246133959749896  # -
      in_plane_bending_4:
        frequency: 128.7044003151676  # Hz
        damping_ratio: 0.01301335787688375  # -
      out_of_plane_bending_4:
        frequency: 135.0238130751746  # Hz
        damping_ratio: 0.018892684152290676  # -
      in_plane_bending_5:
        frequency: 146.10463749092656  # Hz
        damping_ratio: 0.015025192153030232  # -
      out_of_plane_bending_5:
        frequency: 148.89009049869702  # Hz
        damping_ratio: 0.021008914840029463  # -
      out_of_plane_bending_6:
        frequency: 159.2397535876049  # Hz
        damping_ratio: 0.025802947634907245  # -
      in_plane_bending_6:
        frequency: 160.19338598783077  # Hz
        damping_ratio: 0.020507746760099883  # -
      out_of_plane_bending_7:
        frequency: 167.77849683842234  # Hz
        damping_ratio: 0.033840560864203596  # -
      in_plane_bending_7:
        frequency: 170.39632569011607  # Hz
        damping_ratio: 0.030413266423613573  # -
static:
  - pressure: 250000.0  # Pa
    flat:
      deflection: [0.00398960140617656, 0.010114789262019402, 0.014619938224676351, 0.018992291449151082, 0.023367142654118774, 0.027591780420422037]  # m
      fz: [834.1553997274183, 2458.525478543942, 3680.2788099521003, 4865.567759626254, 6078.740194659908, 7237.553805805171]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.00398960140617656, 0.008157673336047626, 0.011418339985985897, 0.014958628266065426, 0.018811948742600944, 0.024001060350128906]  # m
      fz: [775.2660884868048, 1756.0248287913514, 2476.9038612907502, 3216.0333666022793, 3941.6064777220954, 4824.896608692793]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.00398960140617656, 0.008650212861793833, 0.01288413317389376, 0.01726122199953688, 0.0213332761397095, 0.025762955714551873]  # m
      fz: [705.3115274512058, 1594.3653827531405, 2382.0476399676772, 3236.041023041405, 4005.3473803324614, 4825.1198154556605]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0038475030246242167, 0.01927949500958629, 0.02343008822229546, 0.026869750515322265, 0.03004002633507178, 0.03300489520675026]  # m
      fz: [343.7498488021977, 3664.6927682238406, 4689.551081489122, 5585.654569615674, 6433.32648206141, 7237.5025045216325]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0038475030246242167, 0.01587408482158053, 0.019648985790731606, 0.023131529117831694, 0.026760167160378115, 0.03020012372929216]  # m
      fz: [290.1544630735219, 2300.7095570603033, 2970.6990598196185, 3571.9832265095342, 4239.953772133975, 4825.004957329928]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.00398960140617656, 0.010114789262019402, 0.014619938224676351, 0.018992291449151082, 0.023367142654118774, 0.027591780420422037]  # m
        fz: [834.1553997274183, 2458.525478543942, 3680.2788099521003, 4865.567759626254, 6078.740194659908, 7237.553805805171]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.00398960140617656, 0.010114789262019402, 0.014619938224676351, 0.018992291449151082, 0.023367142654118774, 0.027591780420422037]  # m
        fz: [875.8631697137893, 2581.451752471139, 3864.2927504497056, 5108.846147607567, 6382.677204392904, 7599.43149609543]  # N
    lateral_stiffness: 130116.10308612241  # N/m
    longitudinal_stiffness: 355315.51164427155  # N/m
    torsional_stiffness: 4663.367301588863  # N m/rad
    footprint:
      length: 0.12100405197776712  # m
      width: 0.16003260088119048  # m
  - pressure: 2e+05  # Pa
    flat:
      deflection: [0.003984478659768115, 0.011123348446415887, 0.016419344445449867, 0.021783177866653874, 0.026903686864250362, 0.03197456452951415]  # m
      fz: [726.7771264782556, 2367.8265478213043, 3573.660592285082, 4833.026909889091, 6037.052086249063, 7236.940411767985]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003984478659768115, 0.008822292260606601, 0.012741230749441362, 0.017116224012045933, 0.022220371495919142, 0.029634659199810627]  # m
      fz: [682.3815887537445, 1659.3552740050832, 2387.237604658793, 3118.56745887178, 3861.7675636493636, 4824.778347147942]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003984478659768115, 0.00930859903514493, 0.014316703383742808, 0.019724927477679493, 0.02433665904447118, 0.03004498394485058]  # m
      fz: [628.167258385661, 1509.3775763935832, 2291.4224011006622, 3227.8937185338223, 3877.5366996848734, 4824.79619329618]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0038473580164250184, 0.02097075862583782, 0.02606740159929192, 0.030200582055886896, 0.03399419607744569, 0.037602914924225975]  # m
      fz: [311.2440899691385, 3473.0980385573766, 4569.669292589531, 5510.474874719482, 6392.854832214392, 7237.500446214914]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0038473580164250184, 0.0175944338500868, 0.0221432123770832, 0.026548137836139015, 0.030710070368695948, 0.035908214051367224]  # m
      fz: [255.75643946857264, 2222.2383195101615, 2888.7370303242933, 3558.8002255946, 4149.579759971896, 4824.917853719955]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.003984478659768115, 0.011123348446415887, 0.016419344445449867, 0.021783177866653874, 0.026903686864250362, 0.03197456452951415]  # m
        fz: [726.7771264782556, 2367.8265478213043, 3573.660592285082, 4833.026909889091, 6037.052086249063, 7236.940411767985]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.003984478659768115, 0.011123348446415887, 0.016419344445449867, 0.021783177866653874, 0.026903686864250362, 0.03197456452951415]  # m
        fz: [763.1159828021684, 2486.2178752123696, 3752.3436218993365, 5074.6782553835465, 6338.904690561516, 7598.787432356385]  # N
    lateral_stiffness: 114554.58557903668  # N/m
    longitudinal_stiffness: 329893.43318996555  # N/m
    torsional_stiffness: 4894.120719577038  # N m/rad
    footprint:
      length: 0.14652016783634106  # m
      width: 0.1597312653623537  # m
operating:
  nominal_pressure: 250000.0  # Pa
  nominal_load: 4825.0  # N
  ambient_temperature: 293.15  # K
discretization:
  belt_segments: 100
  contact_lines: 18
  contact_spacing: 0.002  # m
  contact_placement: parallel
  random_seed: 1
  max_rim_rotation_per_step: 0.017453292519943295  # rad
provenance:
  tool: "fetire-calc run"
  version: "0.1.0"
  date: "2026-12-18"
  inputs:
    - path: "designs/205_55R16/design.yaml"
      sha256: "5f4446f3edeb4d02db07278cef167208c1c6fbc5d74587e7e1d046ef8ad70c26"
    - path: "templates/passenger_car.yaml"
      sha256: "b43e66f364c4193d354e80be4ff9d1d4cd7876c3a1bb131e872802abe7ef0039"
  assumed: ["geometry.rolling_circumference", "mass.belt_fraction", "friction.adhesion", "friction.sliding", "static[0].rolling", "static[1].rolling"]
  notes: "Computed by the FTire/calc cycle from the FE tire (FETire) of the design: mesh 72 x 25, 10152 DOF, at 2.5 bar and 2 bar. Computed: mass.total (FE mesh), modal (FETire/modal, named modes, modal strain energy damping), static flat, cleat_transversal, cleat_longitudinal, camber_flat, camber_cleat (FETire/static, load control), lateral/longitudinal/torsional stiffness (secant over the tangential travel at the nominal load, mu = 3), footprint (node extents at the nominal load). From the design: geometry, rim, tread, operating. Assumed (not computed): rolling_circumference = 2 pi (R_free - d_nom / 3); belt profile flat; belt_fraction 0.7; friction tables (mu 1.0 as the FE vertical cases); rolling curves = the static flat curve x 1.00 at 10 km/h and x 1.05 at 100 km/h."
---
# Preprocessed internal data, written by preprocessing: current while
# basic_data_sha256 is the SHA-256 of the first document's bytes and the preprocessing
# version matches. Values are SI; their meaning is documented by the model.
preprocessed:
  basic_data_sha256: "355265fb5bcd7241bd13a7c9e73379ef7bafe514a6c803be2af11400eaeb3780"
  preprocessing_version: "1"
  hand_parameterized: false
  internal:
    belt_radius_m: 0.3045
    belt_width_m: 0.15228
    belt_pressure_width_m: 0.05089162389425614
    belt_pressure_width_pressure_sensitivity: -0.6201999564720285
    belt_mass_kg: 6.309605478324114
    belt_reference_pressure_pa: 250000.0
    belt_radial_stiffness_n_m2: 293641.57961737283
    belt_radial_stiffness_quadratic_n_m3: 17702429.98720015
    belt_radial_stiffness_cubic_n_m4: 0.0
    belt_radial_damping_n_s_m2: 72.43393224490082
    belt_radial_maxwell_stiffness_n_m2: 14682.078980868642
    belt_radial_maxwell_damping_n_s_m2: 29.364157961737284
    belt_radial_friction_stiffness_n_m2: 841238.9200557076
    belt_radial_friction_force_n_m: 841.2389200557076
    belt_radial_pressure_sensitivity: 2.7797773555666283
    belt_radial_damping_pressure_sensitivity: -0.12176764322889613
    belt_radial_friction_stiffness_pressure_sensitivity: -0.14942982334112068
    belt_radial_stiffness_quadratic_pressure_sensitivity: -0.5659892510426413
    belt_radial_friction_force_pressure_sensitivity: -0.1494298233411218
    belt_tangential_stiffness_n_m2: 312882.8224167328
    belt_tangential_stiffness_quadratic_n_m3: 0.0
    belt_tangential_stiffness_cubic_n_m4: 0.0
    belt_tangential_damping_n_s_m2: 71.57211327282182
    belt_tangential_maxwell_stiffness_n_m2: 0.0
    belt_tangential_maxwell_damping_n_s_m2: 0.0
    belt_tangential_friction_stiffness_n_m2: 0.0
    belt_tangential_friction_force_n_m: 0.0
    belt_tangential_pressure_sensitivity: 0.4568183971965324
    belt_tangential_damping_pressure_sensitivity: -0.178492725791235
    belt_tangential_friction_stiffness_pressure_sensitivity: 0.4568183971965324
    belt_tangential_stiffness_quadratic_pressure_sensitivity: 0.4568183971965324
    belt_tangential_friction_force_pressure_sensitivity: 0.0
    belt_lateral_stiffness_n_m2: 187732.00290678543
    belt_lateral_stiffness_quadratic_n_m3: 0.0
    belt_lateral_stiffness_cubic_n_m4: 0.0
    belt_lateral_damping_n_s_m2: 30.21748095019375
    belt_lateral_maxwell_stiffness_n_m2: 0.0
    belt_lateral_maxwell_damping_n_s_m2: 0.0
    belt_lateral_friction_stiffness_n_m2: 0.0
    belt_lateral_friction_force_n_m: 0.0
    belt_lateral_pressure_sensitivity: 0.6614135101136993
    belt_lateral_damping_pressure_sensitivity: 0.24725000407226755
    belt_lateral_friction_stiffness_pressure_sensitivity: 0.6614135101136993
    belt_lateral_stiffness_quadratic_pressure_sensitivity: 0.6614135101136993
    belt_lateral_friction_force_pressure_sensitivity: 0.0
    belt_torsion_to_rim_stiffness_n_rad: 0.0
    belt_torsion_to_rim_damping_n_s_rad: 1.0566800705107062
    belt_torsion_to_rim_pressure_sensitivity: 0.0
    belt_torsion_to_rim_damping_pressure_sensitivity: -0.9900966584472106
    belt_bending_to_rim_stiffness_n_rad: 4043.8021984136994
    belt_bending_to_rim_damping_n_s_rad: 0.0
    belt_bending_to_rim_pressure_sensitivity: -6.52398048277297
    belt_bending_to_rim_damping_pressure_sensitivity: 0.0
    belt_extension_stiffness_n: 3045600.0
    belt_extension_pressure_sensitivity: 0.0
    belt_in_plane_bending_stiffness_n_m2: 101.68891547367099
    belt_in_plane_bending_pressure_sensitivity: 1.5878619622237404
    belt_out_of_plane_bending_stiffness_n_m2: 837.0373054464002
    belt_out_of_plane_bending_pressure_sensitivity: -0.0
    belt_torsion_stiffness_n_m2: 71.87770631923199
    belt_torsion_pressure_sensitivity: -11.951947017227482
