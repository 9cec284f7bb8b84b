# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "225/45 R17 91W"
  name: "generic 225/45 R17 91W ultra-high-performance tire built from the passenger_car template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 1.9593645750438549  # m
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
        frequency: 41.41014817104785  # Hz
        damping_ratio: 0.02274634830369002  # -
      out_of_plane_rotation:
        frequency: 49.61456260395867  # Hz
        damping_ratio: 0.030676325010142426  # -
      in_plane_rotation:
        frequency: 51.366102955204305  # Hz
        damping_ratio: 0.03621052069315949  # -
      in_plane_translation:
        frequency: 77.00565304004168  # Hz
        damping_ratio: 0.028115673139767084  # -
      out_of_plane_bending_2:
        frequency: 93.39885292042788  # Hz
        damping_ratio: 0.024723333487657224  # -
      in_plane_bending_2:
        frequency: 100.26639914402672  # Hz
        damping_ratio: 0.018681538235813814  # -
      in_plane_bending_3:
        frequency: 123.7602256653136  # Hz
        damping_ratio: 0.013335977764571629  # -
      out_of_plane_bending_3:
        frequency: 133.3629660921657  # Hz
        damping_ratio: 0.018972014856124587  # -
      in_plane_bending_4:
        frequency: 147.78294062959915  # Hz
        damping_ratio: 0.011420969177049139  # -
      out_of_plane_bending_4:
        frequency: 157.7070849231809  # Hz
        damping_ratio: 0.016944165027443097  # -
      in_plane_bending_5:
        frequency: 170.44297995354472  # Hz
        damping_ratio: 0.012147671922565842  # -
      out_of_plane_bending_5:
        frequency: 175.17124706629005  # Hz
        damping_ratio: 0.017679295108390693  # -
      out_of_plane_bending_6:
        frequency: 189.9130664998497  # Hz
        damping_ratio: 0.020922704375929205  # -
      in_plane_bending_6:
        frequency: 190.0754818324092  # Hz
        damping_ratio: 0.016328457870506588  # -
      out_of_plane_bending_7:
        frequency: 203.92888799841833  # Hz
        damping_ratio: 0.026529549073711967  # -
      in_plane_bending_7:
        frequency: 205.98271460120094  # Hz
        damping_ratio: 0.024323435940094822  # -
  - pressure: 210000.0  # Pa
    modes:
      out_of_plane_translation:
        frequency: 38.7013167659035  # Hz
        damping_ratio: 0.023189597281182625  # -
      out_of_plane_rotation:
        frequency: 46.84176214584792  # Hz
        damping_ratio: 0.03249917778362804  # -
      in_plane_rotation:
        frequency: 49.11760718015347  # Hz
        damping_ratio: 0.03917976127983119  # -
      in_plane_translation:
        frequency: 73.06376407837601  # Hz
        damping_ratio: 0.03023711198454158  # -
      out_of_plane_bending_2:
        frequency: 87.88900282451631  # Hz
        damping_ratio: 0.027038180796463175  # -
      in_plane_bending_2:
        frequency: 93.58960280189717  # Hz
        damping_ratio: 0.020690664733141302  # -
      in_plane_bending_3:
        frequency: 114.30064527260568  # Hz
        damping_ratio: 0.015056661260713833  # -
      out_of_plane_bending_3:
        frequency: 124.33832586292175  # Hz
        damping_ratio: 0.021065722790745083  # -
      in_plane_bending_4:
        frequency: 135.8441287774828  # Hz
        damping_ratio: 0.013055295514005784  # -
      out_of_plane_bending_4:
        frequency: 146.35313206221673  # Hz
        damping_ratio: 0.019029692196982542  # -
      in_plane_bending_5:
        frequency: 156.6361192453914  # Hz
        damping_ratio: 0.013827415843781006  # -
      out_of_plane_bending_5:
        frequency: 162.48553069082732  # Hz
        damping_ratio: 0.019941428466646264  # -
      in_plane_bending_6:
        frequency: 175.5622448994391  # Hz
        damping_ratio: 0.017872373106533248  # -
      out_of_plane_bending_6:
        frequency: 176.7512965831924  # Hz
        damping_ratio: 0.02342102179782392  # -
      out_of_plane_bending_7:
        frequency: 191.0902319601323  # Hz
        damping_ratio: 0.02909379847514123  # -
      in_plane_bending_7:
        frequency: 192.295263662351  # Hz
        damping_ratio: 0.02559700452519981  # -
static:
  - pressure: 260000.0  # Pa
    flat:
      deflection: [0.0035182300253323606, 0.009306299904463387, 0.013337679312910463, 0.017024605382132206, 0.020799484256893732, 0.024281903214538714]  # m
      fz: [784.4825701730691, 2488.9280788360606, 3757.3547378627995, 4899.243083092174, 6099.562856155032, 7237.843828488738]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0035182300253323606, 0.007449596466076512, 0.010390735107969843, 0.013268477144033446, 0.01644616356639453, 0.019964883275512955]  # m
      fz: [732.4882110110398, 1757.5420130182715, 2537.0076176278644, 3250.120358231527, 4026.5069280454477, 4824.975261261932]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0035182300253323606, 0.009039945558481984, 0.013636165763113196, 0.018525371112822594, 0.023233249842955953, 0.030761468269379415]  # m
      fz: [545.364627195388, 1533.833615695988, 2319.0835126052334, 3175.565312582449, 3928.38677816525, 4824.9496152503925]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.003321727079677412, 0.016407999082916465, 0.02042958764188972, 0.023729898288794005, 0.026791305479908285, 0.029569806488499335]  # m
      fz: [349.6715675565421, 3439.4172640783936, 4536.512152691454, 5482.493334313512, 6411.2836018076905, 7237.485416689664]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003321727079677412, 0.01281588281241589, 0.0164733609563413, 0.019782143338548205, 0.022996558397738395, 0.026226425132419576]  # m
      fz: [315.545234968756, 2090.265205976606, 2826.5992300555326, 3505.6438377334593, 4173.483147709474, 4824.978501625424]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.0035182300253323606, 0.009306299904463387, 0.013337679312910463, 0.017024605382132206, 0.020799484256893732, 0.024281903214538714]  # m
        fz: [784.4825701730691, 2488.9280788360606, 3757.3547378627995, 4899.243083092174, 6099.562856155032, 7237.843828488738]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.0035182300253323606, 0.009306299904463387, 0.013337679312910463, 0.017024605382132206, 0.020799484256893732, 0.024281903214538714]  # m
        fz: [823.7066986817226, 2613.3744827778637, 3945.22247475594, 5144.205237246782, 6404.540998962784, 7599.736019913175]  # N
    lateral_stiffness: 186797.14767865028  # N/m
    longitudinal_stiffness: 411102.688919486  # N/m
    torsional_stiffness: 5550.4687414414375  # N m/rad
    footprint:
      length: 0.12146252100055613  # m
      width: 0.17029896861760974  # m
  - pressure: 210000.0  # Pa
    flat:
      deflection: [0.0035131745398104403, 0.010201011474060126, 0.014891856293161154, 0.019283183315669444, 0.02370280093794709, 0.0278908324008733]  # m
      fz: [688.0914040332383, 2409.084866312804, 3676.902770504163, 4858.692819524011, 6090.541668421046, 7237.342583733951]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0035131745398104403, 0.008058543439642475, 0.01150132360646932, 0.015025857834065194, 0.01891103251776293, 0.023736901824740995]  # m
      fz: [646.0005661356547, 1683.049395250853, 2454.792386523206, 3194.4084958837107, 3960.8092432054373, 4824.939831720569]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0035131745398104403, 0.009658290690078489, 0.015110844046992129, 0.020745719037743752, 0.02840457842090533, 0.03339616368736652]  # m
      fz: [495.08421116484124, 1446.8825210042924, 2270.750610660118, 2957.676352217726, 4009.010113437117, 4824.995207908305]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0033213788610740127, 0.018275263820041385, 0.02294906577913405, 0.026748140889578515, 0.03012212516429366, 0.03338511068611099]  # m
      fz: [307.8272777540258, 3387.4208145556336, 4507.107024678093, 5490.602336614731, 6354.487049495148, 7237.81051612826]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0033213788610740127, 0.014277455651636808, 0.018547676540972877, 0.02251910336705659, 0.02630627344759854, 0.030298568619270806]  # m
      fz: [275.82042658525876, 2053.515302275027, 2784.761300029531, 3486.547393035086, 4131.060633774677, 4824.9917552033985]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.0035131745398104403, 0.010201011474060126, 0.014891856293161154, 0.019283183315669444, 0.02370280093794709, 0.0278908324008733]  # m
        fz: [688.0914040332383, 2409.084866312804, 3676.902770504163, 4858.692819524011, 6090.541668421046, 7237.342583733951]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.0035131745398104403, 0.010201011474060126, 0.014891856293161154, 0.019283183315669444, 0.02370280093794709, 0.0278908324008733]  # m
        fz: [722.4959742349002, 2529.5391096284443, 3860.7479090293714, 5101.627460500212, 6395.068751842098, 7599.209712920649]  # N
    lateral_stiffness: 165624.15827029085  # N/m
    longitudinal_stiffness: 387928.02955736744  # N/m
    torsional_stiffness: 6023.191914619827  # N m/rad
    footprint:
      length: 0.12125413140095623  # m
      width: 0.1847874158280604  # m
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
  basic_data_sha256: "f4732584239a7f01aa43bebdfcf495c742a583335e3500effaff9d219d0d6450"
  preprocessing_version: "1"
  hand_parameterized: false
  internal:
    belt_radius_m: 0.30569999999999997
    belt_width_m: 0.1739
    belt_pressure_width_m: 0.132180837606593
    belt_pressure_width_pressure_sensitivity: -0.7763876938755733
    belt_mass_kg: 6.688309049726468
    belt_reference_pressure_pa: 260000.0
    belt_radial_stiffness_n_m2: 129805.19615393272
    belt_radial_stiffness_quadratic_n_m3: 21620532.109912407
    belt_radial_stiffness_cubic_n_m4: 0.0
    belt_radial_damping_n_s_m2: 108.4174997365147
    belt_radial_maxwell_stiffness_n_m2: 6490.259807696636
    belt_radial_maxwell_damping_n_s_m2: 12.980519615393272
    belt_radial_friction_stiffness_n_m2: 1143393.4137637515
    belt_radial_friction_force_n_m: 1143.3934137637516
    belt_radial_pressure_sensitivity: 5.161746566507641
    belt_radial_damping_pressure_sensitivity: -0.047477033412510576
    belt_radial_friction_stiffness_pressure_sensitivity: 0.01776128203628016
    belt_radial_stiffness_quadratic_pressure_sensitivity: 0.04506244154823831
    belt_radial_friction_force_pressure_sensitivity: 0.017761282036280735
    belt_tangential_stiffness_n_m2: 362705.3804018624
    belt_tangential_stiffness_quadratic_n_m3: 0.0
    belt_tangential_stiffness_cubic_n_m4: 0.0
    belt_tangential_damping_n_s_m2: 81.38835621940437
    belt_tangential_maxwell_stiffness_n_m2: 0.0
    belt_tangential_maxwell_damping_n_s_m2: 0.0
    belt_tangential_friction_stiffness_n_m2: 0.0
    belt_tangential_friction_force_n_m: 0.0
    belt_tangential_pressure_sensitivity: 0.44528477457532556
    belt_tangential_damping_pressure_sensitivity: -0.18010737013032535
    belt_tangential_friction_stiffness_pressure_sensitivity: 0.44528477457532556
    belt_tangential_stiffness_quadratic_pressure_sensitivity: 0.44528477457532556
    belt_tangential_friction_force_pressure_sensitivity: 0.0
    belt_lateral_stiffness_n_m2: 235729.71500097166
    belt_lateral_stiffness_quadratic_n_m3: 0.0
    belt_lateral_stiffness_cubic_n_m4: 0.0
    belt_lateral_damping_n_s_m2: 41.21633383335565
    belt_lateral_maxwell_stiffness_n_m2: 0.0
    belt_lateral_maxwell_damping_n_s_m2: 0.0
    belt_lateral_friction_stiffness_n_m2: 0.0
    belt_lateral_friction_force_n_m: 0.0
    belt_lateral_pressure_sensitivity: 0.6580614104295898
    belt_lateral_damping_pressure_sensitivity: 0.24545448547154283
    belt_lateral_friction_stiffness_pressure_sensitivity: 0.6580614104295898
    belt_lateral_stiffness_quadratic_pressure_sensitivity: 0.6580614104295898
    belt_lateral_friction_force_pressure_sensitivity: 0.0
    belt_torsion_to_rim_stiffness_n_rad: 0.0
    belt_torsion_to_rim_damping_n_s_rad: 2.273484269376851
    belt_torsion_to_rim_pressure_sensitivity: 0.0
    belt_torsion_to_rim_damping_pressure_sensitivity: -0.4570891308671182
    belt_bending_to_rim_stiffness_n_rad: 993.8678937854856
    belt_bending_to_rim_damping_n_s_rad: 0.0
    belt_bending_to_rim_pressure_sensitivity: 1.4234603992132955
    belt_bending_to_rim_damping_pressure_sensitivity: 0.0
    belt_extension_stiffness_n: 3478000.0
    belt_extension_pressure_sensitivity: 0.0
    belt_in_plane_bending_stiffness_n_m2: 152.68105399808542
    belt_in_plane_bending_pressure_sensitivity: 1.1128865325281507
    belt_out_of_plane_bending_stiffness_n_m2: 1246.5650770962964
    belt_out_of_plane_bending_pressure_sensitivity: -0.0
    belt_torsion_stiffness_n_m2: 132.02205688708025
    belt_torsion_pressure_sensitivity: -1.5361439758251476
