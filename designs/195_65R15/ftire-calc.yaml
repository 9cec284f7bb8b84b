# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "195/65 R15 91H"
  name: "generic 195/65 R15 91H touring tire built from the passenger_car template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 1.949731956707984  # m
  overall_diameter: 0.6344  # m
  section_width: 0.1960324369144282  # m
  rim_diameter: 0.3802  # m
  rim_width: 0.1524  # m
  tread_width: 0.15  # m
  tread_depth:
    y: [-0.075, -0.055, 0.0, 0.055, 0.075]  # m
    depth: [0.0075, 0.008, 0.008, 0.008, 0.0075]  # m
  cap_base_height: 0.002  # m
  belt_profile:
    y: [-0.075, -0.056249999999999994, -0.0375, -0.01875, 0.0, 0.01875, 0.0375, 0.056249999999999994, 0.075]  # m
    drop: [0.005146052688113356, 0.001782967439484362, 0.0010368178603746836, 0.0004105979699259299, 0.0, 0.0004105979699259299, 0.0010368178603746836, 0.001782967439484362, 0.005146052688113356]  # m
mass:
  total: 8.878334708643438  # kg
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
  - pressure: 229999.99999999997  # Pa
    modes:
      out_of_plane_translation:
        frequency: 36.34324474093652  # Hz
        damping_ratio: 0.01518897588778093  # -
      out_of_plane_rotation:
        frequency: 38.24762935744984  # Hz
        damping_ratio: 0.019901875306200526  # -
      in_plane_rotation:
        frequency: 45.26870560069034  # Hz
        damping_ratio: 0.032983463283964946  # -
      in_plane_translation:
        frequency: 73.05482355243201  # Hz
        damping_ratio: 0.020071922748691268  # -
      out_of_plane_bending_2:
        frequency: 76.17453551847768  # Hz
        damping_ratio: 0.018798674855983737  # -
      in_plane_bending_2:
        frequency: 94.69120818907301  # Hz
        damping_ratio: 0.013779349915625802  # -
      in_plane_bending_3:
        frequency: 113.28518407658815  # Hz
        damping_ratio: 0.011531548468013155  # -
      out_of_plane_bending_3:
        frequency: 114.42616233614353  # Hz
        damping_ratio: 0.016753559058339997  # -
      in_plane_bending_4:
        frequency: 130.81621341656233  # Hz
        damping_ratio: 0.011841373423693126  # -
      out_of_plane_bending_4:
        frequency: 135.44968222132286  # Hz
        damping_ratio: 0.017249608018005284  # -
      in_plane_bending_5:
        frequency: 145.83550166070617  # Hz
        damping_ratio: 0.01476870009050222  # -
      out_of_plane_bending_5:
        frequency: 147.4235644594987  # Hz
        damping_ratio: 0.020339344578193214  # -
      out_of_plane_bending_6:
        frequency: 155.04272234699218  # Hz
        damping_ratio: 0.02661915315044894  # -
      in_plane_bending_6:
        frequency: 156.84206387393425  # Hz
        damping_ratio: 0.02156807658364722  # -
      out_of_plane_bending_7:
        frequency: 160.3139252022189  # Hz
        damping_ratio: 0.037417128472742964  # -
      in_plane_bending_7:
        frequency: 163.51538292380073  # Hz
        damping_ratio: 0.033814924364560524  # -
  - pressure: 179999.99999999997  # Pa
    modes:
      out_of_plane_translation:
        frequency: 33.495941707350255  # Hz
        damping_ratio: 0.015611865493635942  # -
      out_of_plane_rotation:
        frequency: 35.3493790012722  # Hz
        damping_ratio: 0.022073796805229938  # -
      in_plane_rotation:
        frequency: 42.85589540452877  # Hz
        damping_ratio: 0.03633130996288274  # -
      in_plane_translation:
        frequency: 68.11190762137309  # Hz
        damping_ratio: 0.022176798238252467  # -
      out_of_plane_bending_2:
        frequency: 70.56180131354512  # Hz
        damping_ratio: 0.020927052261390577  # -
      in_plane_bending_2:
        frequency: 87.05125445369568  # Hz
        damping_ratio: 0.015510873389591975  # -
      in_plane_bending_3:
        frequency: 103.30520381352049  # Hz
        damping_ratio: 0.013170687062331392  # -
      out_of_plane_bending_3:
        frequency: 105.34750159353905  # Hz
        damping_ratio: 0.018683589604696328  # -
      in_plane_bending_4:
        frequency: 118.91809680259423  # Hz
        damping_ratio: 0.013619057812590112  # -
      out_of_plane_bending_4:
        frequency: 124.33938284440073  # Hz
        damping_ratio: 0.01938289929798031  # -
      in_plane_bending_5:
        frequency: 132.7956163910998  # Hz
        damping_ratio: 0.016787324806100453  # -
      out_of_plane_bending_5:
        frequency: 135.49376151346448  # Hz
        damping_ratio: 0.022871072780588295  # -
      out_of_plane_bending_6:
        frequency: 143.35185073583355  # Hz
        damping_ratio: 0.029470601658898424  # -
      in_plane_bending_6:
        frequency: 143.93256127549296  # Hz
        damping_ratio: 0.023633266304345323  # -
      out_of_plane_bending_7:
        frequency: 150.04168213085367  # Hz
        damping_ratio: 0.03971545384405104  # -
      in_plane_bending_7:
        frequency: 152.3465470160112  # Hz
        damping_ratio: 0.03511563885525607  # -
static:
  - pressure: 229999.99999999997  # Pa
    flat:
      deflection: [0.004568243691773087, 0.01080646780435722, 0.01582135459726892, 0.020836419045682425, 0.025804207431191887, 0.030516133206007778]  # m
      fz: [924.5875705093928, 2422.1046837521726, 3625.921528340536, 4837.394570201315, 6075.538703862582, 7237.524804601676]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004568243691773087, 0.008751690141108959, 0.012445710592725262, 0.016614580762908046, 0.021454909701688063, 0.028539533676988173]  # m
      fz: [864.8759735166864, 1738.6828833722768, 2442.4158784403235, 3159.60160766379, 3882.856785916951, 4824.751611870458]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004568243691773087, 0.00964840301499107, 0.01420473426411122, 0.01919823009468568, 0.023468019097932717, 0.028004705331259774]  # m
      fz: [735.4848732684318, 1626.9226187155962, 2372.77075820759, 3277.6055830174764, 3936.4408745514693, 4824.954496493111]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.004445375901647417, 0.020460562431571766, 0.025082026349703863, 0.02891140916041571, 0.03245786385659706, 0.035910529251948584]  # m
      fz: [380.6544011165818, 3563.562923955406, 4617.527927287454, 5536.096651988514, 6399.465895898661, 7237.518198560278]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004445375901647417, 0.016184107900239348, 0.02069137064223434, 0.02500725577587109, 0.02911849882435028, 0.03450811578717324]  # m
      fz: [339.7096332172664, 2108.4547766044784, 2809.9294539481753, 3503.5453034863585, 4106.829771167547, 4824.841034018555]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.004568243691773087, 0.01080646780435722, 0.01582135459726892, 0.020836419045682425, 0.025804207431191887, 0.030516133206007778]  # m
        fz: [924.5875705093928, 2422.1046837521726, 3625.921528340536, 4837.394570201315, 6075.538703862582, 7237.524804601676]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.004568243691773087, 0.01080646780435722, 0.01582135459726892, 0.020836419045682425, 0.025804207431191887, 0.030516133206007778]  # m
        fz: [970.8169490348624, 2543.2099179397815, 3807.217604757563, 5079.264298711381, 6379.3156390557115, 7599.40104483176]  # N
    lateral_stiffness: 110128.6468700107  # N/m
    longitudinal_stiffness: 311773.73206452694  # N/m
    torsional_stiffness: 4360.294122187669  # N m/rad
    footprint:
      length: 0.1468312259465276  # m
      width: 0.14819170968004325  # m
  - pressure: 179999.99999999997  # Pa
    flat:
      deflection: [0.00456340593174321, 0.011904420661352973, 0.017991173385485077, 0.024246376241762603, 0.030152125021033573, 0.035908605331494516]  # m
      fz: [800.3117819529305, 2291.5846710714877, 3502.9208192468523, 4795.937796452045, 6003.617449901093, 7238.219667823267]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.00456340593174321, 0.009492729364217616, 0.014068972010967868, 0.019451278910180125, 0.026361723381625082, 0.03712836427973614]  # m
      fz: [753.7972000130634, 1617.5323039722982, 2325.8291124617895, 3026.301305783691, 3788.2371198534493, 4824.627927309015]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.00456340593174321, 0.010548200279674957, 0.016091890552192265, 0.021486606323311876, 0.027303174274288255, 0.035034818739455305]  # m
      fz: [638.4490531711081, 1528.2232720530428, 2369.370441215483, 3147.3560475707245, 4006.660697442977, 4825.021258114923]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0044469229656568, 0.022415844949723936, 0.028228350813662477, 0.032889735811778384, 0.03732782515335864, 0.041582768325769806]  # m
      fz: [341.33080647713484, 3347.635914604053, 4489.740533566806, 5435.875676995731, 6346.305766555267, 7238.054246843137]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0044469229656568, 0.018448713764192923, 0.02388437204476648, 0.029087782005361128, 0.034852161653198474, 0.04342338136718598]  # m
      fz: [288.17608744706916, 2065.338854262381, 2778.0944691684654, 3414.646040240717, 4027.7106014360284, 4824.876057855634]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.00456340593174321, 0.011904420661352973, 0.017991173385485077, 0.024246376241762603, 0.030152125021033573, 0.035908605331494516]  # m
        fz: [800.3117819529305, 2291.5846710714877, 3502.9208192468523, 4795.937796452045, 6003.617449901093, 7238.219667823267]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.00456340593174321, 0.011904420661352973, 0.017991173385485077, 0.024246376241762603, 0.030152125021033573, 0.035908605331494516]  # m
        fz: [840.327371050577, 2406.163904625062, 3678.066860209195, 5035.734686274648, 6303.798322396148, 7600.13065121443]  # N
    lateral_stiffness: 95126.41872176729  # N/m
    longitudinal_stiffness: 285648.4507015631  # N/m
    torsional_stiffness: 4526.9835264300245  # N m/rad
    footprint:
      length: 0.14728000892317814  # m
      width: 0.14774023243185458  # m
operating:
  nominal_pressure: 229999.99999999997  # Pa
  nominal_load: 4825.0  # N
  ambient_temperature: 293.15  # K
discretization:
  belt_segments: 100
  contact_lines: 16
  contact_spacing: 0.002  # m
  contact_placement: parallel
  random_seed: 1
  max_rim_rotation_per_step: 0.017453292519943295  # rad
provenance:
  tool: "fetire-calc run"
  version: "0.1.0"
  date: "2026-12-18"
  inputs:
    - path: "designs/195_65R15/design.yaml"
      sha256: "e05f468e1d408ff73fe20a69d0cab948a061b99d9ad78942284bec00993a8e61"
    - path: "templates/passenger_car.yaml"
      sha256: "b43e66f364c4193d354e80be4ff9d1d4cd7876c3a1bb131e872802abe7ef0039"
  assumed: ["geometry.rolling_circumference", "mass.belt_fraction", "friction.adhesion", "friction.sliding", "static[0].rolling", "static[1].rolling"]
  notes: "Computed by the FTire/calc cycle from the FE tire (FETire) of the design: mesh 72 x 25, 10152 DOF, at 2.3 bar and 1.8 bar. Computed: mass.total (FE mesh), modal (FETire/modal, named modes, modal strain energy damping), static flat, cleat_transversal, cleat_longitudinal, camber_flat, camber_cleat (FETire/static, load control), lateral/longitudinal/torsional stiffness (secant over the tangential travel at the nominal load, mu = 3), footprint (node extents at the nominal load). From the design: geometry, rim, tread, operating. Assumed (not computed): rolling_circumference = 2 pi (R_free - d_nom / 3); belt profile flat; belt_fraction 0.7; friction tables (mu 1.0 as the FE vertical cases); rolling curves = the static flat curve x 1.00 at 10 km/h and x 1.05 at 100 km/h."
