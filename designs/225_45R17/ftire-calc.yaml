# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "225/45 R17 91W"
  name: "generic 225/45 R17 91W ultra-high-performance tire built from the passenger_car template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 1.9595849581915592  # m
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
        frequency: 45.2049772142853  # Hz
        damping_ratio: 0.0314692548301575  # -
      in_plane_rotation:
        frequency: 51.460155957942256  # Hz
        damping_ratio: 0.03611088308660879  # -
      out_of_plane_rotation:
        frequency: 51.47025622474222  # Hz
        damping_ratio: 0.03514702689581999  # -
      in_plane_translation:
        frequency: 77.5978474059305  # Hz
        damping_ratio: 0.03026546990259469  # -
      out_of_plane_bending_2:
        frequency: 93.53338786270315  # Hz
        damping_ratio: 0.026834038054299906  # -
      in_plane_bending_2:
        frequency: 100.490207824232  # Hz
        damping_ratio: 0.020502043427620933  # -
      in_plane_bending_3:
        frequency: 124.12755533704652  # Hz
        damping_ratio: 0.015462883943187672  # -
      out_of_plane_bending_3:
        frequency: 134.0184784983585  # Hz
        damping_ratio: 0.02251593506330217  # -
      in_plane_bending_4:
        frequency: 148.68623128802577  # Hz
        damping_ratio: 0.014035600128674164  # -
      out_of_plane_bending_4:
        frequency: 159.57050932993783  # Hz
        damping_ratio: 0.02162261517702039  # -
      in_plane_bending_5:
        frequency: 172.40640786415398  # Hz
        damping_ratio: 0.015056638370247778  # -
      out_of_plane_bending_5:
        frequency: 178.59022127759584  # Hz
        damping_ratio: 0.022765272220723685  # -
      in_plane_bending_6:
        frequency: 193.900837288508  # Hz
        damping_ratio: 0.018918012628167544  # -
      out_of_plane_bending_6:
        frequency: 195.13050928116567  # Hz
        damping_ratio: 0.025448508310692265  # -
      out_of_plane_bending_7:
        frequency: 210.91325945337283  # Hz
        damping_ratio: 0.02938807667597818  # -
      in_plane_bending_7:
        frequency: 212.27287213241584  # Hz
        damping_ratio: 0.025773370356742042  # -
  - pressure: 210000.0  # Pa
    modes:
      out_of_plane_translation:
        frequency: 42.66834399247948  # Hz
        damping_ratio: 0.032589544227477604  # -
      out_of_plane_rotation:
        frequency: 48.92733989481006  # Hz
        damping_ratio: 0.03728221596851052  # -
      in_plane_rotation:
        frequency: 49.20480377551803  # Hz
        damping_ratio: 0.03906611342806611  # -
      in_plane_translation:
        frequency: 73.79609518769674  # Hz
        damping_ratio: 0.03294742903768888  # -
      out_of_plane_bending_2:
        frequency: 88.15460742211913  # Hz
        damping_ratio: 0.02971860117609246  # -
      in_plane_bending_2:
        frequency: 93.89532739200918  # Hz
        damping_ratio: 0.02308259866991696  # -
      in_plane_bending_3:
        frequency: 114.74323201028986  # Hz
        damping_ratio: 0.01775050332376124  # -
      out_of_plane_bending_3:
        frequency: 125.11331782268626  # Hz
        damping_ratio: 0.025378990927240854  # -
      in_plane_bending_4:
        frequency: 136.8213645734527  # Hz
        damping_ratio: 0.016241373157889216  # -
      out_of_plane_bending_4:
        frequency: 148.33324987432746  # Hz
        damping_ratio: 0.024546717160272305  # -
      in_plane_bending_5:
        frequency: 158.59085586520467  # Hz
        damping_ratio: 0.017250696353858442  # -
      out_of_plane_bending_5:
        frequency: 165.94091062056648  # Hz
        damping_ratio: 0.025814443526740526  # -
      in_plane_bending_6:
        frequency: 179.07727360429325  # Hz
        damping_ratio: 0.02085503773382744  # -
      out_of_plane_bending_6:
        frequency: 181.79232255639778  # Hz
        damping_ratio: 0.02860756948204253  # -
      out_of_plane_bending_7:
        frequency: 197.539408911415  # Hz
        damping_ratio: 0.032539122302690786  # -
      in_plane_bending_7:
        frequency: 197.78192621885003  # Hz
        damping_ratio: 0.027291869985790813  # -
static:
  - pressure: 260000.0  # Pa
    flat:
      deflection: [0.003518039330267529, 0.009277376891397845, 0.013278691011716377, 0.016923730370715474, 0.020650086967134856, 0.024033853220704674]  # m
      fz: [787.9320640931368, 2494.6139711371743, 3765.183581580072, 4905.6604441627915, 6110.124804485391, 7237.31595879578]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003518039330267529, 0.0074294645375958, 0.01035449655658902, 0.013216313396722546, 0.016352002820443204, 0.01983587878359817]  # m
      fz: [735.6194202137029, 1760.2007665967149, 2539.02440485946, 3255.317329931405, 4027.0118900807392, 4824.995869067058]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003518039330267529, 0.009023515707227335, 0.013598652339673256, 0.018460976010888055, 0.02313411743256709, 0.030561052635804116]  # m
      fz: [546.7646791116161, 1536.1665454583897, 2321.4070155460854, 3178.1609427459284, 3926.7378220387545, 4824.56465769999]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0033210591270569564, 0.016251246656651622, 0.020298317998199342, 0.023504318307306208, 0.026512088618279903, 0.029260328178542926]  # m
      fz: [353.61864550821133, 3410.436809140062, 4543.866435949061, 5480.346586450399, 6405.458196707363, 7237.924787956849]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0033210591270569564, 0.012723297733257302, 0.016368886676099027, 0.01967000572151231, 0.022865502404810806, 0.02606860764043321]  # m
      fz: [318.3666456595107, 2085.0190826838866, 2822.26049448542, 3504.3905858020653, 4173.401779244281, 4824.998942352731]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.003518039330267529, 0.009277376891397845, 0.013278691011716377, 0.016923730370715474, 0.020650086967134856, 0.024033853220704674]  # m
        fz: [787.9320640931368, 2494.6139711371743, 3765.183581580072, 4905.6604441627915, 6110.124804485391, 7237.31595879578]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.003518039330267529, 0.009277376891397845, 0.013278691011716377, 0.016923730370715474, 0.020650086967134856, 0.024033853220704674]  # m
        fz: [827.3286672977937, 2619.344669694033, 3953.4427606590757, 5150.943466370932, 6415.631044709661, 7599.181756735569]  # N
    lateral_stiffness: 214451.5149290874  # N/m
    longitudinal_stiffness: 413707.32630874583  # N/m
    torsional_stiffness: 5646.9349343800795  # N m/rad
    footprint:
      length: 0.1218140540255119  # m
      width: 0.17035171753631817  # m
  - pressure: 210000.0  # Pa
    flat:
      deflection: [0.0035130147865872485, 0.010157277477829695, 0.014798643531539712, 0.01912402063635097, 0.023440687411235353, 0.027484495614346162]  # m
      fz: [692.1439899451275, 2417.2346623083504, 3687.143517165996, 4872.186617062736, 6102.839767650169, 7237.788318935731]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0035130147865872485, 0.008030749238478171, 0.011445114171925345, 0.014944370658733533, 0.01877039874631292, 0.02351881256900494]  # m
      fz: [649.3946661525798, 1687.307982593804, 2457.3713886020137, 3200.3278483418576, 3963.002094219156, 4824.98881542185]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0035130147865872485, 0.009635016193234558, 0.015055197947333749, 0.020655564944110732, 0.02829479494932454, 0.033251362126073665]  # m
      fz: [496.74077620629095, 1449.7986435211026, 2273.0726650617034, 2957.5809288559226, 4021.2005394816447, 4824.966522792316]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.003320794750096702, 0.01805842888974811, 0.02268715594762143, 0.026438394116573245, 0.02975775629023541, 0.032936314391210704]  # m
      fz: [312.09680410449766, 3381.457860215741, 4505.250226520219, 5491.713808206051, 6358.634941140594, 7237.503786410574]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003320794750096702, 0.014151421139423671, 0.0183994524047177, 0.022352910056514644, 0.026113214175183412, 0.030053451957777116]  # m
      fz: [278.7844086895803, 2048.5001983882307, 2780.7054375753564, 3485.079288870561, 4131.892493839073, 4824.999367667458]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.0035130147865872485, 0.010157277477829695, 0.014798643531539712, 0.01912402063635097, 0.023440687411235353, 0.027484495614346162]  # m
        fz: [692.1439899451275, 2417.2346623083504, 3687.143517165996, 4872.186617062736, 6102.839767650169, 7237.788318935731]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.0035130147865872485, 0.010157277477829695, 0.014798643531539712, 0.01912402063635097, 0.023440687411235353, 0.027484495614346162]  # m
        fz: [726.7511894423839, 2538.096395423768, 3871.5006930242957, 5115.7959479158735, 6407.981756032677, 7599.677734882518]  # N
    lateral_stiffness: 194292.71007173555  # N/m
    longitudinal_stiffness: 389239.48601732746  # N/m
    torsional_stiffness: 6226.66587485017  # N m/rad
    footprint:
      length: 0.12125883742583793  # m
      width: 0.18469417033168292  # m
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
  date: "2026-12-17"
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
  basic_data_sha256: "fcc1ec136cab4e4fbbe7834c50fe19767914127d7ca5770ba4f250564c47f86c"
  preprocessing_version: "1"
  hand_parameterized: false
  internal:
    belt_radius_m: 0.30569999999999997
    belt_width_m: 0.1739
    belt_pressure_width_m: 0.11028718163198362
    belt_pressure_width_pressure_sensitivity: -0.8572711906660665
    belt_mass_kg: 6.688309049726468
    belt_reference_pressure_pa: 260000.0
    belt_radial_stiffness_n_m2: 138940.8475623899
    belt_radial_stiffness_quadratic_n_m3: 23125043.243803438
    belt_radial_stiffness_cubic_n_m4: 0.0
    belt_radial_damping_n_s_m2: 124.76339443826092
    belt_radial_maxwell_stiffness_n_m2: 6947.042378119496
    belt_radial_maxwell_damping_n_s_m2: 13.894084756238993
    belt_radial_friction_stiffness_n_m2: 1158382.3679941946
    belt_radial_friction_force_n_m: 1158.3823679941947
    belt_radial_pressure_sensitivity: 5.155629158279788
    belt_radial_damping_pressure_sensitivity: -0.18395443487774257
    belt_radial_friction_stiffness_pressure_sensitivity: -0.04295941506894475
    belt_radial_stiffness_quadratic_pressure_sensitivity: -0.07920932448614862
    belt_radial_friction_force_pressure_sensitivity: -0.04295941506894359
    belt_tangential_stiffness_n_m2: 364034.8471016608
    belt_tangential_stiffness_quadratic_n_m3: 0.0
    belt_tangential_stiffness_cubic_n_m4: 0.0
    belt_tangential_damping_n_s_m2: 81.31302102398016
    belt_tangential_maxwell_stiffness_n_m2: 0.0
    belt_tangential_maxwell_damping_n_s_m2: 0.0
    belt_tangential_friction_stiffness_n_m2: 0.0
    belt_tangential_friction_force_n_m: 0.0
    belt_tangential_pressure_sensitivity: 0.4458141411230744
    belt_tangential_damping_pressure_sensitivity: -0.17900375325439138
    belt_tangential_friction_stiffness_pressure_sensitivity: 0.4458141411230744
    belt_tangential_stiffness_quadratic_pressure_sensitivity: 0.4458141411230744
    belt_tangential_friction_force_pressure_sensitivity: 0.0
    belt_lateral_stiffness_n_m2: 280913.92737525405
    belt_lateral_stiffness_quadratic_n_m3: 0.0
    belt_lateral_stiffness_cubic_n_m4: 0.0
    belt_lateral_damping_n_s_m2: 62.24774216016931
    belt_lateral_maxwell_stiffness_n_m2: 0.0
    belt_lateral_maxwell_damping_n_s_m2: 0.0
    belt_lateral_friction_stiffness_n_m2: 0.0
    belt_lateral_friction_force_n_m: 0.0
    belt_lateral_pressure_sensitivity: 0.5672121845116542
    belt_lateral_damping_pressure_sensitivity: 0.11706326549733512
    belt_lateral_friction_stiffness_pressure_sensitivity: 0.5672121845116542
    belt_lateral_stiffness_quadratic_pressure_sensitivity: 0.5672121845116542
    belt_lateral_friction_force_pressure_sensitivity: 0.0
    belt_torsion_to_rim_stiffness_n_rad: 0.0
    belt_torsion_to_rim_damping_n_s_rad: 1.5886761250204542
    belt_torsion_to_rim_pressure_sensitivity: 0.0
    belt_torsion_to_rim_damping_pressure_sensitivity: -0.6486757052583106
    belt_bending_to_rim_stiffness_n_rad: 1002.2225437390747
    belt_bending_to_rim_damping_n_s_rad: 0.0
    belt_bending_to_rim_pressure_sensitivity: 1.429195539329119
    belt_bending_to_rim_damping_pressure_sensitivity: 0.0
    belt_extension_stiffness_n: 3478000.0
    belt_extension_pressure_sensitivity: 0.0
    belt_in_plane_bending_stiffness_n_m2: 165.60263123998953
    belt_in_plane_bending_pressure_sensitivity: 1.1192338571335652
    belt_out_of_plane_bending_stiffness_n_m2: 1246.5650770962964
    belt_out_of_plane_bending_pressure_sensitivity: -0.0
    belt_torsion_stiffness_n_m2: 127.67522261881595
    belt_torsion_pressure_sensitivity: -2.178290656322552
