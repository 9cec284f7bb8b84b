# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "225/45 R17 91W"
  name: "generic 225/45 R17 91W ultra-high-performance tire built from the passenger_car template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 1.9595857104094534  # m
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
        frequency: 45.20497721488687  # Hz
        damping_ratio: 0.031469254830690976  # -
      in_plane_rotation:
        frequency: 51.4601559584229  # Hz
        damping_ratio: 0.03611088308593659  # -
      out_of_plane_rotation:
        frequency: 51.47025622516538  # Hz
        damping_ratio: 0.035147026895553574  # -
      in_plane_translation:
        frequency: 77.597847405716  # Hz
        damping_ratio: 0.030265469902970184  # -
      out_of_plane_bending_2:
        frequency: 93.5333878627906  # Hz
        damping_ratio: 0.02683403805461069  # -
      in_plane_bending_2:
        frequency: 100.490207824096  # Hz
        damping_ratio: 0.020502043428183934  # -
      in_plane_bending_3:
        frequency: 124.12755533710676  # Hz
        damping_ratio: 0.015462883943772791  # -
      out_of_plane_bending_3:
        frequency: 134.0184784984524  # Hz
        damping_ratio: 0.022515935064003317  # -
      in_plane_bending_4:
        frequency: 148.68623128830063  # Hz
        damping_ratio: 0.01403560012922936  # -
      out_of_plane_bending_4:
        frequency: 159.5705093303459  # Hz
        damping_ratio: 0.02162261517778698  # -
      in_plane_bending_5:
        frequency: 172.40640786457223  # Hz
        damping_ratio: 0.015056638370910353  # -
      out_of_plane_bending_5:
        frequency: 178.59022127806628  # Hz
        damping_ratio: 0.022765272221435835  # -
      in_plane_bending_6:
        frequency: 193.90083728880865  # Hz
        damping_ratio: 0.018918012629840206  # -
      out_of_plane_bending_6:
        frequency: 195.13050928137676  # Hz
        damping_ratio: 0.025448508310715306  # -
      out_of_plane_bending_7:
        frequency: 210.9132594533646  # Hz
        damping_ratio: 0.029388076677343535  # -
      in_plane_bending_7:
        frequency: 212.2728721325218  # Hz
        damping_ratio: 0.02577337035742077  # -
  - pressure: 210000.0  # Pa
    modes:
      out_of_plane_translation:
        frequency: 42.668343990748475  # Hz
        damping_ratio: 0.03258954422878164  # -
      out_of_plane_rotation:
        frequency: 48.9273398939041  # Hz
        damping_ratio: 0.03728221596932962  # -
      in_plane_rotation:
        frequency: 49.204803774638314  # Hz
        damping_ratio: 0.03906611342912602  # -
      in_plane_translation:
        frequency: 73.79609518699682  # Hz
        damping_ratio: 0.03294742903822098  # -
      out_of_plane_bending_2:
        frequency: 88.1546074217391  # Hz
        damping_ratio: 0.029718601176370107  # -
      in_plane_bending_2:
        frequency: 93.89532739123973  # Hz
        damping_ratio: 0.023082598670175137  # -
      in_plane_bending_3:
        frequency: 114.74323200941221  # Hz
        damping_ratio: 0.017750503323904602  # -
      out_of_plane_bending_3:
        frequency: 125.11331782182984  # Hz
        damping_ratio: 0.0253789909274579  # -
      in_plane_bending_4:
        frequency: 136.82136457243885  # Hz
        damping_ratio: 0.01624137315799607  # -
      out_of_plane_bending_4:
        frequency: 148.33324987303575  # Hz
        damping_ratio: 0.02454671716046464  # -
      in_plane_bending_5:
        frequency: 158.5908558640292  # Hz
        damping_ratio: 0.017250696354017325  # -
      out_of_plane_bending_5:
        frequency: 165.94091061897973  # Hz
        damping_ratio: 0.025814443526918723  # -
      in_plane_bending_6:
        frequency: 179.0772736029184  # Hz
        damping_ratio: 0.02085503773414554  # -
      out_of_plane_bending_6:
        frequency: 181.7923225546462  # Hz
        damping_ratio: 0.02860756948219741  # -
      out_of_plane_bending_7:
        frequency: 197.53940890959475  # Hz
        damping_ratio: 0.032539122303185876  # -
      in_plane_bending_7:
        frequency: 197.78192621725515  # Hz
        damping_ratio: 0.02729186998591395  # -
static:
  - pressure: 260000.0  # Pa
    flat:
      deflection: [0.0035180393302617747, 0.00927702241229681, 0.013278070272271911, 0.01692323082910266, 0.02064971900418212, 0.024035075578499907]  # m
      fz: [787.9752828950141, 2494.6520223356556, 3765.1186131533827, 4905.615236657355, 6110.119323891092, 7237.519980697779]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0035180393302617747, 0.007429400626062545, 0.010354425619861664, 0.01321625928874551, 0.01635190273909107, 0.019835692361568423]  # m
      fz: [735.6296076178762, 1760.197698926045, 2539.0173055490086, 3255.3225586800436, 4027.0082933716208, 4824.977104739595]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0035180393302617747, 0.009023515706897998, 0.013598652355586056, 0.0184609761622953, 0.023134115594146694, 0.030623783846326948]  # m
      fz: [546.7646791393174, 1536.166542734824, 2321.4069989376812, 3178.161187491744, 3926.737415827301, 4824.953272997153]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0033210591270571807, 0.016251246348550394, 0.02024320435425256, 0.02350697258094251, 0.026529041992092023, 0.029264383912674673]  # m
      fz: [353.61865352259485, 3433.756218246816, 4535.410143545922, 5482.883616662948, 6410.862476213034, 7237.4921652400735]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0033210591270571807, 0.012723297797702126, 0.01636852978027507, 0.019669857185681924, 0.022865346780571512, 0.02606892315908195]  # m
      fz: [318.3666436213734, 2085.124266699662, 2822.250605154864, 3504.4134524019937, 4173.406004215884, 4824.979842522307]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.0035180393302617747, 0.00927702241229681, 0.013278070272271911, 0.01692323082910266, 0.02064971900418212, 0.024035075578499907]  # m
        fz: [787.9752828950141, 2494.6520223356556, 3765.1186131533827, 4905.615236657355, 6110.119323891092, 7237.519980697779]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.0035180393302617747, 0.00927702241229681, 0.013278070272271911, 0.01692323082910266, 0.02064971900418212, 0.024035075578499907]  # m
        fz: [827.3740470397648, 2619.3846234524385, 3953.3745438110523, 5150.895998490223, 6415.625290085647, 7599.395979732668]  # N
    lateral_stiffness: 214179.3544019691  # N/m
    longitudinal_stiffness: 412884.76217110205  # N/m
    torsional_stiffness: 5588.630249946221  # N m/rad
    footprint:
      length: 0.12146065366682046  # m
      width: 0.1702484130827329  # m
  - pressure: 210000.0  # Pa
    flat:
      deflection: [0.003513014786586943, 0.010156474893577346, 0.014797460450183287, 0.0191231513585043, 0.023440574884699965, 0.027485508704146455]  # m
      fz: [692.2196092069296, 2417.241037046012, 3687.003678799377, 4872.012333779669, 6102.862698466487, 7237.499888749111]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003513014786586943, 0.008030749252682831, 0.011445115065932446, 0.014944370281837373, 0.01877039865373673, 0.02351856708595931]  # m
      fz: [649.3946643854749, 1687.307782750144, 2457.3715985742824, 3200.3277693775044, 3963.00208178234, 4824.946150051414]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003513014786586943, 0.009635016602891289, 0.015054320188740939, 0.020654237657241743, 0.02829119848710176, 0.033251191027131255]  # m
      fz: [496.7407463886494, 1449.919097167297, 2273.1128478996807, 2957.7189403826483, 4022.002063715607, 4825.003520252361]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0033207947500970905, 0.018058428831043374, 0.02268696027460642, 0.026438462608618946, 0.02975774722571791, 0.03293860027156176]  # m
      fz: [312.0968052941137, 3381.530080135818, 4505.211678002134, 5491.748291333241, 6358.685966371174, 7237.501886740133]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0033207947500970905, 0.014151420512200866, 0.01839945197870416, 0.022352909765843733, 0.026113214056933842, 0.03005383356232936]  # m
      fz: [278.78442390173126, 2048.500093893493, 2780.705367716711, 3485.079237717876, 4131.892476391458, 4824.992328012487]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.003513014786586943, 0.010156474893577346, 0.014797460450183287, 0.0191231513585043, 0.023440574884699965, 0.027485508704146455]  # m
        fz: [692.2196092069296, 2417.241037046012, 3687.003678799377, 4872.012333779669, 6102.862698466487, 7237.499888749111]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.003513014786586943, 0.010156474893577346, 0.014797460450183287, 0.0191231513585043, 0.023440574884699965, 0.027485508704146455]  # m
        fz: [726.8305896672761, 2538.1030888983128, 3871.3538627393464, 5115.612950468652, 6408.005833389811, 7599.374883186567]  # N
    lateral_stiffness: 194268.5416233163  # N/m
    longitudinal_stiffness: 389232.74911472196  # N/m
    torsional_stiffness: 6225.888421500428  # N m/rad
    footprint:
      length: 0.12125893322983887  # m
      width: 0.18469420078775528  # m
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
  basic_data_sha256: "d795f9ed1efc9c5477debdb6200363f90f90cc707952cd62785d24b98788fd14"
  preprocessing_version: "1"
  hand_parameterized: false
  internal:
    belt_radius_m: 0.30569999999999997
    belt_width_m: 0.1739
    belt_pressure_width_m: 0.11028107645981883
    belt_pressure_width_pressure_sensitivity: -0.857606728626987
    belt_mass_kg: 6.688309049726468
    belt_reference_pressure_pa: 260000.0
    belt_radial_stiffness_n_m2: 138949.2221587638
    belt_radial_stiffness_quadratic_n_m3: 23115778.497996002
    belt_radial_stiffness_cubic_n_m4: 0.0
    belt_radial_damping_n_s_m2: 124.76339434063556
    belt_radial_maxwell_stiffness_n_m2: 6947.46110793819
    belt_radial_maxwell_damping_n_s_m2: 13.894922215876381
    belt_radial_friction_stiffness_n_m2: 1158373.9923113813
    belt_radial_friction_force_n_m: 1158.3739923113812
    belt_radial_pressure_sensitivity: 5.155830830616649
    belt_radial_damping_pressure_sensitivity: -0.1839544236418517
    belt_radial_friction_stiffness_pressure_sensitivity: -0.043021179311688855
    belt_radial_stiffness_quadratic_pressure_sensitivity: -0.07482275202714402
    belt_radial_friction_force_pressure_sensitivity: -0.04302117931169001
    belt_tangential_stiffness_n_m2: 364034.84710490005
    belt_tangential_stiffness_quadratic_n_m3: 0.0
    belt_tangential_stiffness_cubic_n_m4: 0.0
    belt_tangential_damping_n_s_m2: 81.31302102350624
    belt_tangential_maxwell_stiffness_n_m2: 0.0
    belt_tangential_maxwell_damping_n_s_m2: 0.0
    belt_tangential_friction_stiffness_n_m2: 0.0
    belt_tangential_friction_force_n_m: 0.0
    belt_tangential_pressure_sensitivity: 0.44581414124474195
    belt_tangential_damping_pressure_sensitivity: -0.17900375333137533
    belt_tangential_friction_stiffness_pressure_sensitivity: 0.44581414124474195
    belt_tangential_stiffness_quadratic_pressure_sensitivity: 0.44581414124474195
    belt_tangential_friction_force_pressure_sensitivity: 0.0
    belt_lateral_stiffness_n_m2: 280913.9273831417
    belt_lateral_stiffness_quadratic_n_m3: 0.0
    belt_lateral_stiffness_cubic_n_m4: 0.0
    belt_lateral_damping_n_s_m2: 62.24774216191218
    belt_lateral_maxwell_stiffness_n_m2: 0.0
    belt_lateral_maxwell_damping_n_s_m2: 0.0
    belt_lateral_friction_stiffness_n_m2: 0.0
    belt_lateral_friction_force_n_m: 0.0
    belt_lateral_pressure_sensitivity: 0.5672121848997901
    belt_lateral_damping_pressure_sensitivity: 0.11706326568836146
    belt_lateral_friction_stiffness_pressure_sensitivity: 0.5672121848997901
    belt_lateral_stiffness_quadratic_pressure_sensitivity: 0.5672121848997901
    belt_lateral_friction_force_pressure_sensitivity: 0.0
    belt_torsion_to_rim_stiffness_n_rad: 0.0
    belt_torsion_to_rim_damping_n_s_rad: 1.5900535627980212
    belt_torsion_to_rim_pressure_sensitivity: 0.0
    belt_torsion_to_rim_damping_pressure_sensitivity: -0.6436057734692253
    belt_bending_to_rim_stiffness_n_rad: 1002.2044493685779
    belt_bending_to_rim_damping_n_s_rad: 0.0
    belt_bending_to_rim_pressure_sensitivity: 1.4278979816282078
    belt_bending_to_rim_damping_pressure_sensitivity: 0.0
    belt_extension_stiffness_n: 3478000.0
    belt_extension_pressure_sensitivity: 0.0
    belt_in_plane_bending_stiffness_n_m2: 165.66127630426925
    belt_in_plane_bending_pressure_sensitivity: 1.113323896106044
    belt_out_of_plane_bending_stiffness_n_m2: 1246.5650770962964
    belt_out_of_plane_bending_pressure_sensitivity: -0.0
    belt_torsion_stiffness_n_m2: 137.98282788174032
    belt_torsion_pressure_sensitivity: -1.6268170695571444
