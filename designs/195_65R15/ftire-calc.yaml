# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "195/65 R15 91H"
  name: "generic 195/65 R15 91H touring tire built from the passenger_car template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 1.9514514059877919  # m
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
        frequency: 40.16199232223191  # Hz
        damping_ratio: 0.020991747048642092  # -
      out_of_plane_rotation:
        frequency: 42.38213994494504  # Hz
        damping_ratio: 0.026821682099657025  # -
      in_plane_rotation:
        frequency: 45.544174203039105  # Hz
        damping_ratio: 0.032765428688540606  # -
      in_plane_translation:
        frequency: 75.80583299990965  # Hz
        damping_ratio: 0.02328709977681373  # -
      out_of_plane_bending_2:
        frequency: 79.01773351788316  # Hz
        damping_ratio: 0.022102003338826847  # -
      in_plane_bending_2:
        frequency: 96.65105723942916  # Hz
        damping_ratio: 0.01596415237527658  # -
      in_plane_bending_3:
        frequency: 114.57835786811286  # Hz
        damping_ratio: 0.013030707014619728  # -
      out_of_plane_bending_3:
        frequency: 116.77926960669784  # Hz
        damping_ratio: 0.019081197973003644  # -
      in_plane_bending_4:
        frequency: 132.0432684015223  # Hz
        damping_ratio: 0.01336112729737463  # -
      out_of_plane_bending_4:
        frequency: 137.8996478541085  # Hz
        damping_ratio: 0.019738806612188273  # -
      in_plane_bending_5:
        frequency: 147.9716132538566  # Hz
        damping_ratio: 0.01652956395015723  # -
      out_of_plane_bending_5:
        frequency: 150.9572455214437  # Hz
        damping_ratio: 0.02308183572736698  # -
      out_of_plane_bending_6:
        frequency: 161.34069847550134  # Hz
        damping_ratio: 0.028686912582681273  # -
      in_plane_bending_6:
        frequency: 161.67471725051453  # Hz
        damping_ratio: 0.022801973842470666  # -
      out_of_plane_bending_7:
        frequency: 171.6090494399553  # Hz
        damping_ratio: 0.03607105097754146  # -
      in_plane_bending_7:
        frequency: 173.601071613997  # Hz
        damping_ratio: 0.03184161187423202  # -
  - pressure: 179999.99999999997  # Pa
    modes:
      out_of_plane_translation:
        frequency: 37.135841617590245  # Hz
        damping_ratio: 0.021613404372342316  # -
      out_of_plane_rotation:
        frequency: 39.49391651443858  # Hz
        damping_ratio: 0.028975234813754757  # -
      in_plane_rotation:
        frequency: 43.09054870163891  # Hz
        damping_ratio: 0.03617174389864852  # -
      in_plane_translation:
        frequency: 71.02913407057567  # Hz
        damping_ratio: 0.0256076507864613  # -
      out_of_plane_bending_2:
        frequency: 73.55378319520453  # Hz
        damping_ratio: 0.024611432330688406  # -
      in_plane_bending_2:
        frequency: 89.15311557309597  # Hz
        damping_ratio: 0.018076783463728596  # -
      in_plane_bending_3:
        frequency: 104.7117448385567  # Hz
        damping_ratio: 0.015050649513140004  # -
      out_of_plane_bending_3:
        frequency: 107.8488997019862  # Hz
        damping_ratio: 0.021573722254122102  # -
      in_plane_bending_4:
        frequency: 120.28142961570622  # Hz
        damping_ratio: 0.015542117300402036  # -
      out_of_plane_bending_4:
        frequency: 126.97914741540193  # Hz
        damping_ratio: 0.022513244049271894  # -
      in_plane_bending_5:
        frequency: 135.07343708193497  # Hz
        damping_ratio: 0.018985525166207207  # -
      out_of_plane_bending_5:
        frequency: 139.2479954162641  # Hz
        damping_ratio: 0.02628372011329182  # -
      in_plane_bending_6:
        frequency: 148.69134875673902  # Hz
        damping_ratio: 0.025419385749720694  # -
      out_of_plane_bending_6:
        frequency: 149.70414783808775  # Hz
        damping_ratio: 0.03229788497601299  # -
      out_of_plane_bending_7:
        frequency: 160.72135264105623  # Hz
        damping_ratio: 0.0398004809818183  # -
      in_plane_bending_7:
        frequency: 161.60632231864093  # Hz
        damping_ratio: 0.034376828907378185  # -
static:
  - pressure: 229999.99999999997  # Pa
    flat:
      deflection: [0.004571633841804128, 0.010680860673243003, 0.015520010969178492, 0.020335261522476566, 0.025097528137342326, 0.02961312627035736]  # m
      fz: [942.1783278197224, 2452.4197403233993, 3653.1374109511853, 4856.754160079864, 6091.447486483783, 7237.499223119372]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004571633841804128, 0.008649065091034157, 0.012259181130890924, 0.016297975340614806, 0.020978701024006202, 0.027697400272129854]  # m
      fz: [883.7821548629762, 1751.5937742261578, 2457.113378186883, 3170.7873719104036, 3895.3352982985143, 4824.9788180171745]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004571633841804128, 0.010235457973296388, 0.015340953229026073, 0.02039209641651224, 0.02638261173602232, 0.03240836085744745]  # m
      fz: [670.6484427773631, 1572.6530564444738, 2392.284011163358, 3113.7419365737765, 4134.515010319322, 4824.524414485087]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.00444400870604865, 0.01926546625651177, 0.02404218345421455, 0.02785908308502549, 0.03137634443519021, 0.03486813029202398]  # m
      fz: [409.45871628070745, 3392.262024097935, 4524.149828461109, 5478.548703739169, 6355.824338846303, 7237.5031559373165]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.00444400870604865, 0.015412219486765497, 0.019979485802676077, 0.024167525739766597, 0.028347192019705154, 0.033563726785811175]  # m
      fz: [361.6820335988091, 2036.0723619787234, 2779.6067826077565, 3462.3145354510716, 4097.284762932324, 4824.9856932177445]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.004571633841804128, 0.010680860673243003, 0.015520010969178492, 0.020335261522476566, 0.025097528137342326, 0.02961312627035736]  # m
        fz: [942.1783278197224, 2452.4197403233993, 3653.1374109511853, 4856.754160079864, 6091.447486483783, 7237.499223119372]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.004571633841804128, 0.010680860673243003, 0.015520010969178492, 0.020335261522476566, 0.025097528137342326, 0.02961312627035736]  # m
        fz: [989.2872442107085, 2575.0407273395695, 3835.7942814987446, 5099.591868083858, 6396.019860807973, 7599.374184275341]  # N
    lateral_stiffness: 135085.82439483094  # N/m
    longitudinal_stiffness: 319612.146582672  # N/m
    torsional_stiffness: 4620.70663261555  # N m/rad
    footprint:
      length: 0.14681339865913406  # m
      width: 0.14780298108288475  # m
  - pressure: 179999.99999999997  # Pa
    flat:
      deflection: [0.004566850317765945, 0.011775966300480854, 0.017610060457853967, 0.023596120517638056, 0.029246748679284618, 0.03467158653712701]  # m
      fz: [813.8537631595475, 2329.9141306000092, 3533.3013159637253, 4815.950126493989, 6021.482281281661, 7237.505824785248]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004566850317765945, 0.009366652670940771, 0.013821536456640025, 0.01902430950103795, 0.02566309333886492, 0.03567265822099623]  # m
      fz: [771.3771325613293, 1631.552130236674, 2340.6332870687056, 3040.0574136170685, 3803.942978764311, 4824.976939328651]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004566850317765945, 0.011115111725641672, 0.017172718072338024, 0.023533947976183578, 0.030219737704370024, 0.03609562259035485]  # m
      fz: [590.6229185291279, 1491.4998212369728, 2294.681637831338, 3110.3757712843462, 3681.6089438214913, 4824.970810004381]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0044458458800690805, 0.021915506976180464, 0.02754340834042906, 0.03187513938884676, 0.036166649031608294, 0.04022898825406559]  # m
      fz: [350.53224067172795, 3359.766392258768, 4531.617947330076, 5439.196723367473, 6350.432281065251, 7237.681672359085]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0044458458800690805, 0.017392253705861303, 0.022865865895754046, 0.028140213304200908, 0.033777477095044674, 0.04188587746266296]  # m
      fz: [310.0876294285834, 1987.7701715876594, 2716.987797583256, 3388.839431209067, 4022.0528850019887, 4824.988564766415]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.004566850317765945, 0.011775966300480854, 0.017610060457853967, 0.023596120517638056, 0.029246748679284618, 0.03467158653712701]  # m
        fz: [813.8537631595475, 2329.9141306000092, 3533.3013159637253, 4815.950126493989, 6021.482281281661, 7237.505824785248]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.004566850317765945, 0.011775966300480854, 0.017610060457853967, 0.023596120517638056, 0.029246748679284618, 0.03467158653712701]  # m
        fz: [854.5464513175249, 2446.4098371300097, 3709.9663817619116, 5056.7476328186885, 6322.556395345744, 7599.38111602451]  # N
    lateral_stiffness: 116983.11262458192  # N/m
    longitudinal_stiffness: 291683.31773585535  # N/m
    torsional_stiffness: 4866.89093624027  # N m/rad
    footprint:
      length: 0.14679455001352876  # m
      width: 0.14789773110761495  # m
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
  date: "2026-12-17"
  inputs:
    - path: "designs/195_65R15/design.yaml"
      sha256: "e05f468e1d408ff73fe20a69d0cab948a061b99d9ad78942284bec00993a8e61"
    - path: "templates/passenger_car.yaml"
      sha256: "b43e66f364c4193d354e80be4ff9d1d4cd7876c3a1bb131e872802abe7ef0039"
  assumed: ["geometry.rolling_circumference", "mass.belt_fraction", "friction.adhesion", "friction.sliding", "static[0].rolling", "static[1].rolling"]
  notes: "Computed by the FTire/calc cycle from the FE tire (FETire) of the design: mesh 72 x 25, 11880 DOF, at 2.3 bar and 1.8 bar. Computed: mass.total (FE mesh), modal (FETire/modal, named modes, modal strain energy damping), static flat, cleat_transversal, cleat_longitudinal, camber_flat, camber_cleat (FETire/static, load control), lateral/longitudinal/torsional stiffness (secant over the tangential travel at the nominal load, mu = 3), footprint (node extents at the nominal load). From the design: geometry, rim, tread, operating. Assumed (not computed): rolling_circumference = 2 pi (R_free - d_nom / 3); belt profile flat; belt_fraction 0.7; friction tables (mu 1.0 as the FE vertical cases); rolling curves = the static flat curve x 1.00 at 10 km/h and x 1.05 at 100 km/h."
