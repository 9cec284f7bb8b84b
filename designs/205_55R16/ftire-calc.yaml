# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "205/55 R16 91V"
  name: "generic 205/55 R16 91V summer tire built from the passenger_car template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 1.9479599947001172  # m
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
  total: 9.013517668300116  # kg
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
        frequency: 42.38271302004388  # Hz
        damping_ratio: 0.025203354207614607  # -
      out_of_plane_rotation:
        frequency: 46.21850461942252  # Hz
        damping_ratio: 0.030853948227476183  # -
      in_plane_rotation:
        frequency: 49.3837169254038  # Hz
        damping_ratio: 0.03494316341782538  # -
      in_plane_translation:
        frequency: 77.1958793250998  # Hz
        damping_ratio: 0.026290930161387577  # -
      out_of_plane_bending_2:
        frequency: 85.344005733279  # Hz
        damping_ratio: 0.023824809848873883  # -
      in_plane_bending_2:
        frequency: 99.3122527257104  # Hz
        damping_ratio: 0.01759229406188492  # -
      in_plane_bending_3:
        frequency: 120.48896560410556  # Hz
        damping_ratio: 0.01352191917753187  # -
      out_of_plane_bending_3:
        frequency: 125.0857149107969  # Hz
        damping_ratio: 0.01971535480336701  # -
      in_plane_bending_4:
        frequency: 141.88452499345206  # Hz
        damping_ratio: 0.012884081511315891  # -
      out_of_plane_bending_4:
        frequency: 148.96463012871314  # Hz
        damping_ratio: 0.019323512638262503  # -
      in_plane_bending_5:
        frequency: 161.9053722351512  # Hz
        damping_ratio: 0.014907889726088284  # -
      out_of_plane_bending_5:
        frequency: 165.3607091972517  # Hz
        damping_ratio: 0.02133316458715754  # -
      out_of_plane_bending_6:
        frequency: 179.0756022486018  # Hz
        damping_ratio: 0.025262223494001652  # -
      in_plane_bending_6:
        frequency: 179.40099735899244  # Hz
        damping_ratio: 0.019836698364278232  # -
      out_of_plane_bending_7:
        frequency: 192.3186560939592  # Hz
        damping_ratio: 0.030752464660839512  # -
      in_plane_bending_7:
        frequency: 194.36529967769476  # Hz
        damping_ratio: 0.027406558313765463  # -
  - pressure: 2e+05  # Pa
    modes:
      out_of_plane_translation:
        frequency: 39.671318500948075  # Hz
        damping_ratio: 0.025938473703819714  # -
      out_of_plane_rotation:
        frequency: 43.55074002346158  # Hz
        damping_ratio: 0.03291071765714594  # -
      in_plane_rotation:
        frequency: 47.048320570873216  # Hz
        damping_ratio: 0.03803463925877358  # -
      in_plane_translation:
        frequency: 72.9489335353617  # Hz
        damping_ratio: 0.02866213157772823  # -
      out_of_plane_bending_2:
        frequency: 80.06738671301743  # Hz
        damping_ratio: 0.026351159223850427  # -
      in_plane_bending_2:
        frequency: 92.36155562229477  # Hz
        damping_ratio: 0.019772530536195675  # -
      in_plane_bending_3:
        frequency: 110.99584847131199  # Hz
        damping_ratio: 0.0154900183766181  # -
      out_of_plane_bending_3:
        frequency: 116.4449839520678  # Hz
        damping_ratio: 0.022133216092434675  # -
      in_plane_bending_4:
        frequency: 130.24257999792567  # Hz
        damping_ratio: 0.01486746824845251  # -
      out_of_plane_bending_4:
        frequency: 138.22559333118832  # Hz
        damping_ratio: 0.02186570530232323  # -
      in_plane_bending_5:
        frequency: 148.79188233330416  # Hz
        damping_ratio: 0.016998507445483202  # -
      out_of_plane_bending_5:
        frequency: 153.54337092761028  # Hz
        damping_ratio: 0.024121486980761428  # -
      in_plane_bending_6:
        frequency: 165.85249858120628  # Hz
        damping_ratio: 0.021901035996713808  # -
      out_of_plane_bending_6:
        frequency: 166.95489796440077  # Hz
        damping_ratio: 0.028302560769519258  # -
      out_of_plane_bending_7:
        frequency: 180.558565996529  # Hz
        damping_ratio: 0.03388370743412309  # -
      in_plane_bending_7:
        frequency: 181.54256624053568  # Hz
        damping_ratio: 0.02932185804419567  # -
static:
  - pressure: 250000.0  # Pa
    flat:
      deflection: [0.003994050614559275, 0.01004424706941415, 0.01439622290421333, 0.018608939878710273, 0.022812506595617142, 0.02677480844925763]  # m
      fz: [844.1207055256909, 2493.0693024525253, 3708.3426220309916, 4886.4343355469, 6098.370703191923, 7237.487797512021]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003994050614559275, 0.008133799887339399, 0.011288541221915785, 0.014715869497985775, 0.01844468147965101, 0.023400270112307175]  # m
      fz: [780.4419334131853, 1779.531464050229, 2494.561699623642, 3228.3432456376936, 3951.517787363502, 4824.916151539695]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003994050614559275, 0.00935932330065466, 0.01400306518696226, 0.01882434448847897, 0.02336407110389585, 0.028190308605040605]  # m
      fz: [625.276941026438, 1566.4813399694297, 2358.403695104058, 3213.908948680904, 3914.651505562589, 4824.989523038881]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0038459197420076577, 0.018634780360871073, 0.02275206431503558, 0.026094463702743927, 0.029209866378703583, 0.03208553363183349]  # m
      fz: [357.8193135061021, 3612.750863092721, 4667.870544075416, 5565.033840350401, 6433.283970144286, 7237.5037538460565]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0038459197420076577, 0.014830366503155392, 0.018756071698193363, 0.02228301817348839, 0.025879136128893282, 0.02947076647625485]  # m
      fz: [315.7588189343166, 2171.7569877216943, 2889.7673857303403, 3526.5194813586545, 4193.281321675012, 4825.0084425645355]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.003994050614559275, 0.01004424706941415, 0.01439622290421333, 0.018608939878710273, 0.022812506595617142, 0.02677480844925763]  # m
        fz: [844.1207055256909, 2493.0693024525253, 3708.3426220309916, 4886.4343355469, 6098.370703191923, 7237.487797512021]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.003994050614559275, 0.01004424706941415, 0.01439622290421333, 0.018608939878710273, 0.022812506595617142, 0.02677480844925763]  # m
        fz: [886.3267408019756, 2617.722767575152, 3893.7597531325414, 5130.7560523242455, 6403.289238351519, 7599.362187387622]  # N
    lateral_stiffness: 161479.09790502876  # N/m
    longitudinal_stiffness: 364195.03270357114  # N/m
    torsional_stiffness: 4856.285907092638  # N m/rad
    footprint:
      length: 0.12090270836898127  # m
      width: 0.1596492184682305  # m
  - pressure: 2e+05  # Pa
    flat:
      deflection: [0.003989016562644401, 0.011022123586256448, 0.01613463042896222, 0.021225256691946835, 0.026120423743734668, 0.030930712713179577]  # m
      fz: [737.3474125708415, 2400.7773605921557, 3613.851820478602, 4853.465268542098, 6059.268798688215, 7237.485308558596]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003989016562644401, 0.008771442557110168, 0.012564106439152074, 0.01679265357218248, 0.021722018323400604, 0.02873958881221439]  # m
      fz: [689.8284588640005, 1680.9611742529078, 2404.5964203968897, 3131.1236890912355, 3874.071339195381, 4824.8540861468555]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003989016562644401, 0.010103600111889367, 0.015621473292400413, 0.02119608374475566, 0.028738203657519557, 0.033834194008565834]  # m
      fz: [556.8844828751412, 1482.7937394917665, 2311.9509768535627, 2990.0753237205963, 4160.605251816955, 4824.816040100356]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.003846085292893491, 0.02086287634014345, 0.025644212577758084, 0.029479519564514573, 0.033015330038368144, 0.03638880351036515]  # m
      fz: [313.0105658525421, 3573.2658484193585, 4648.949453043326, 5559.186144618522, 6410.910471035854, 7237.5067515387]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003846085292893491, 0.016541053177887097, 0.02118507970637512, 0.025512629763797354, 0.029784840419276884, 0.03485131918678611]  # m
      fz: [275.65517877218747, 2122.5308698724107, 2834.5390689105825, 3503.7309953152435, 4133.751961672669, 4824.94987830117]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.003989016562644401, 0.011022123586256448, 0.01613463042896222, 0.021225256691946835, 0.026120423743734668, 0.030930712713179577]  # m
        fz: [737.3474125708415, 2400.7773605921557, 3613.851820478602, 4853.465268542098, 6059.268798688215, 7237.485308558596]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.003989016562644401, 0.011022123586256448, 0.01613463042896222, 0.021225256691946835, 0.026120423743734668, 0.030930712713179577]  # m
        fz: [774.2147831993835, 2520.8162286217635, 3794.544411502532, 5096.138531969203, 6362.232238622626, 7599.359573986527]  # N
    lateral_stiffness: 144198.41567537078  # N/m
    longitudinal_stiffness: 340058.89245148696  # N/m
    torsional_stiffness: 5292.512730629866  # N m/rad
    footprint:
      length: 0.14641129829848532  # m
      width: 0.15970103678609182  # m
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
  notes: "Computed by the FTire/calc cycle from the FE tire (FETire) of the design: mesh 72 x 25, 11880 DOF, at 2.5 bar and 2 bar. Computed: mass.total (FE mesh), modal (FETire/modal, named modes, modal strain energy damping), static flat, cleat_transversal, cleat_longitudinal, camber_flat, camber_cleat (FETire/static, load control), lateral/longitudinal/torsional stiffness (secant over the tangential travel at the nominal load, mu = 3), footprint (node extents at the nominal load). From the design: geometry, rim, tread, operating. Assumed (not computed): rolling_circumference = 2 pi (R_free - d_nom / 3); belt profile flat; belt_fraction 0.7; friction tables (mu 1.0 as the FE vertical cases); rolling curves = the static flat curve x 1.00 at 10 km/h and x 1.05 at 100 km/h."
