# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "195/65 R15 91H"
  name: "generic 195/65 R15 91H touring tire built from the passenger_car template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 1.9514519743864145  # m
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
  total: 8.878366351121423  # kg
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
        frequency: 40.16199232304132  # Hz
        damping_ratio: 0.020991747048171378  # -
      out_of_plane_rotation:
        frequency: 42.382139945694234  # Hz
        damping_ratio: 0.026821682099168676  # -
      in_plane_rotation:
        frequency: 45.54417420374964  # Hz
        damping_ratio: 0.032765428687465264  # -
      in_plane_translation:
        frequency: 75.80583300087567  # Hz
        damping_ratio: 0.02328709977650018  # -
      out_of_plane_bending_2:
        frequency: 79.01773351858431  # Hz
        damping_ratio: 0.022102003338658038  # -
      in_plane_bending_2:
        frequency: 96.65105724050925  # Hz
        damping_ratio: 0.01596415237508973  # -
      in_plane_bending_3:
        frequency: 114.57835786937075  # Hz
        damping_ratio: 0.013030707014445862  # -
      out_of_plane_bending_3:
        frequency: 116.77926960783095  # Hz
        damping_ratio: 0.019081197972773266  # -
      in_plane_bending_4:
        frequency: 132.04326840323958  # Hz
        damping_ratio: 0.013361127297086684  # -
      out_of_plane_bending_4:
        frequency: 137.8996478559945  # Hz
        damping_ratio: 0.019738806611722698  # -
      in_plane_bending_5:
        frequency: 147.9716132563158  # Hz
        damping_ratio: 0.0165295639495646  # -
      out_of_plane_bending_5:
        frequency: 150.9572455242944  # Hz
        damping_ratio: 0.023081835726518066  # -
      out_of_plane_bending_6:
        frequency: 161.34069847947262  # Hz
        damping_ratio: 0.028686912580291993  # -
      in_plane_bending_6:
        frequency: 161.67471725404172  # Hz
        damping_ratio: 0.022801973842256525  # -
      out_of_plane_bending_7:
        frequency: 171.60904944513433  # Hz
        damping_ratio: 0.03607105097461188  # -
      in_plane_bending_7:
        frequency: 173.60107161882522  # Hz
        damping_ratio: 0.031841611872949045  # -
  - pressure: 179999.99999999997  # Pa
    modes:
      out_of_plane_translation:
        frequency: 37.13584161763235  # Hz
        damping_ratio: 0.021613404372680105  # -
      out_of_plane_rotation:
        frequency: 39.49391651441486  # Hz
        damping_ratio: 0.028975234814198576  # -
      in_plane_rotation:
        frequency: 43.09054870167839  # Hz
        damping_ratio: 0.03617174389854888  # -
      in_plane_translation:
        frequency: 71.02913407073183  # Hz
        damping_ratio: 0.025607650786416095  # -
      out_of_plane_bending_2:
        frequency: 73.55378319530654  # Hz
        damping_ratio: 0.024611432330712373  # -
      in_plane_bending_2:
        frequency: 89.1531155733086  # Hz
        damping_ratio: 0.018076783463667263  # -
      in_plane_bending_3:
        frequency: 104.71174483884138  # Hz
        damping_ratio: 0.015050649513055191  # -
      out_of_plane_bending_3:
        frequency: 107.84889970221718  # Hz
        damping_ratio: 0.02157372225403667  # -
      in_plane_bending_4:
        frequency: 120.28142961606504  # Hz
        damping_ratio: 0.015542117300291394  # -
      out_of_plane_bending_4:
        frequency: 126.97914741570685  # Hz
        damping_ratio: 0.022513244049116615  # -
      in_plane_bending_5:
        frequency: 135.07343708233827  # Hz
        damping_ratio: 0.018985525166076222  # -
      out_of_plane_bending_5:
        frequency: 139.24799541662503  # Hz
        damping_ratio: 0.026283720113100185  # -
      in_plane_bending_6:
        frequency: 148.6913487571878  # Hz
        damping_ratio: 0.025419385749560493  # -
      out_of_plane_bending_6:
        frequency: 149.70414783850126  # Hz
        damping_ratio: 0.03229788497578236  # -
      out_of_plane_bending_7:
        frequency: 160.72135264150566  # Hz
        damping_ratio: 0.03980048098155013  # -
      in_plane_bending_7:
        frequency: 161.6063223191117  # Hz
        damping_ratio: 0.034376828907194984  # -
static:
  - pressure: 229999.99999999997  # Pa
    flat:
      deflection: [0.004571633841803907, 0.01068021743257197, 0.015519130694661275, 0.020334919442347613, 0.025097255730843482, 0.029620378691067317]  # m
      fz: [942.2646235843476, 2452.420693266404, 3652.993551879252, 4856.7362647557875, 6091.436246331597, 7237.457099572749]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004571633841803907, 0.008649065091194395, 0.012259181131068563, 0.016297975340489632, 0.020978701025909312, 0.027696186055703547]  # m
      fz: [883.7821548345324, 1751.593774227346, 2457.1133782311726, 3170.7873716879176, 3895.3352985721085, 4824.818938505582]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004571633841803907, 0.010235457973299679, 0.01534021755646195, 0.02039099244220994, 0.026381143917516732, 0.0325748017271281]  # m
      fz: [670.6484427769776, 1572.7548213564737, 2392.3164890400403, 3113.7586021103616, 4134.339835583671, 4825.05884465212]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.004444008706051542, 0.019265165503812222, 0.023990018811839917, 0.02788069751825312, 0.03140230839112023, 0.03487089494482387]  # m
      fz: [409.4665549913637, 3410.5829127272887, 4513.3299879914075, 5482.68857185245, 6361.647659296167, 7238.014459531753]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004444008706051542, 0.01541221948719812, 0.01997948580300296, 0.024167525738765572, 0.028347192021548246, 0.03356443527368165]  # m
      fz: [361.6820335859184, 2036.0723620358822, 2779.6067828099535, 3462.314535132065, 4097.303986794231, 4824.90740077027]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.004571633841803907, 0.01068021743257197, 0.015519130694661275, 0.020334919442347613, 0.025097255730843482, 0.029620378691067317]  # m
        fz: [942.2646235843476, 2452.420693266404, 3652.993551879252, 4856.7362647557875, 6091.436246331597, 7237.457099572749]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.004571633841803907, 0.01068021743257197, 0.015519130694661275, 0.020334919442347613, 0.025097255730843482, 0.029620378691067317]  # m
        fz: [989.3778547635651, 2575.0417279297244, 3835.643229473215, 5099.5730779935775, 6396.008058648177, 7599.329954551386]  # N
    lateral_stiffness: 135016.02498797185  # N/m
    longitudinal_stiffness: 319655.8031025296  # N/m
    torsional_stiffness: 4614.925615132734  # N m/rad
    footprint:
      length: 0.14660914708464537  # m
      width: 0.1478033893470445  # m
  - pressure: 179999.99999999997  # Pa
    flat:
      deflection: [0.004566850317765536, 0.011775119482172615, 0.01760956518414765, 0.023595674706259142, 0.029218092774577563, 0.03468083269894542]  # m
      fz: [813.9386211847157, 2329.773120993991, 3533.2421100568795, 4820.11828426657, 6014.593111312975, 7237.5051893789805]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004566850317765536, 0.009366652671137947, 0.013821536456659698, 0.019024309503410525, 0.025663093338032513, 0.035675825936026355]  # m
      fz: [771.3771325345939, 1631.5521302705076, 2340.633286823576, 3040.057413910805, 3803.9429786427195, 4824.77129436965]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004566850317765536, 0.011114485870409627, 0.0171700389012919, 0.023531318160939212, 0.030220578008913944, 0.036095288750050386]  # m
      fz: [590.6724620440579, 1491.711486378557, 2294.6309172494657, 3110.0588961038297, 3681.952166850634, 4825.008322538844]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.004445845880069677, 0.021914561705090582, 0.027489498540569535, 0.03192370483871941, 0.03619201493130096, 0.04020783976758811]  # m
      fz: [350.5502900273149, 3375.7154033914358, 4516.181123971234, 5446.49110189631, 6360.062208743981, 7237.042736024891]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004445845880069677, 0.01739333679737353, 0.022866560384514182, 0.02814025389431771, 0.033777231182696925, 0.04188431313694749]  # m
      fz: [310.0633567156243, 1987.9179709812686, 2717.1263167852944, 3388.900317809789, 4022.1106655397393, 4824.9193189620055]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.004566850317765536, 0.011775119482172615, 0.01760956518414765, 0.023595674706259142, 0.029218092774577563, 0.03468083269894542]  # m
        fz: [813.9386211847157, 2329.773120993991, 3533.2421100568795, 4820.11828426657, 6014.593111312975, 7237.5051893789805]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.004566850317765536, 0.011775119482172615, 0.01760956518414765, 0.023595674706259142, 0.029218092774577563, 0.03468083269894542]  # m
        fz: [854.6355522439515, 2446.261777043691, 3709.9042155597235, 5061.124198479899, 6315.322766878625, 7599.38044884793]  # N
    lateral_stiffness: 116817.38520157101  # N/m
    longitudinal_stiffness: 291815.518253382  # N/m
    torsional_stiffness: 4831.945045013332  # N m/rad
    footprint:
      length: 0.14707399877245983  # m
      width: 0.14789797628241377  # m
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
  notes: "Computed by the FTire/calc cycle from the FE tire (FETire) of the design: mesh 72 x 25, 11880 DOF, at 2.3 bar and 1.8 bar. Computed: mass.total (FE mesh), modal (FETire/modal, named modes, modal strain energy damping), static flat, cleat_transversal, cleat_longitudinal, camber_flat, camber_cleat (FETire/static, load control), lateral/longitudinal/torsional stiffness (secant over the tangential travel at the nominal load, mu = 3), footprint (node extents at the nominal load). From the design: geometry, rim, tread, operating. Assumed (not computed): rolling_circumference = 2 pi (R_free - d_nom / 3); belt profile flat; belt_fraction 0.7; friction tables (mu 1.0 as the FE vertical cases); rolling curves = the static flat curve x 1.00 at 10 km/h and x 1.05 at 100 km/h."
