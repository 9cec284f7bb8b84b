# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "315/80 R22.5 156/150L"
  name: "generic 315/80 R22.5 156/150L steer-axle tire built from the truck_bus template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 3.3310534038065085  # m
  overall_diameter: 1.0754  # m
  section_width: 0.31795354647430485  # m
  rim_diameter: 0.5715  # m
  rim_width: 0.2286  # m
  tread_width: 0.26  # m
  tread_depth:
    y: [-0.13, -0.1, 0.0, 0.1, 0.13]  # m
    depth: [0.015, 0.017, 0.017, 0.017, 0.015]  # m
  cap_base_height: 0.003  # m
  belt_profile:
    y: [-0.13, -0.0975, -0.065, -0.0325, 0.0, 0.0325, 0.065, 0.0975, 0.13]  # m
    drop: [0.01218166691476108, 0.0034972480629997804, 0.0017620679698325814, 0.000759395567868304, 0.0, 0.000759395567868304, 0.0017620679698325814, 0.0034972480629997804, 0.01218166691476108]  # m
mass:
  total: 59.367049692614295  # kg
  belt_fraction: 0.7  # -
tread:
  rubber_modulus: 5e+06  # Pa
  net_to_gross: 0.75  # -
  rubber_loss_factor: 0.15  # -
friction:
  adhesion: 1.0  # -
  sliding:
    sliding_speed: [0.0, 1.0, 10.0, 30.0]  # m/s
    mu: [1.0, 0.95, 0.85, 0.7]  # -
modal:
  - pressure: 850000.0  # Pa
    modes:
      in_plane_rotation:
        frequency: 33.96730010551079  # Hz
        damping_ratio: 0.014238897854400264  # -
      out_of_plane_translation:
        frequency: 37.07546231235031  # Hz
        damping_ratio: 0.020415473538584153  # -
      out_of_plane_rotation:
        frequency: 39.40530014351819  # Hz
        damping_ratio: 0.023740972459956048  # -
      in_plane_translation:
        frequency: 72.16610378686367  # Hz
        damping_ratio: 0.019980456226333727  # -
      out_of_plane_bending_2:
        frequency: 73.64380335577827  # Hz
        damping_ratio: 0.023939777064927135  # -
      in_plane_bending_2:
        frequency: 94.28001177090897  # Hz
        damping_ratio: 0.016170894613257047  # -
      in_plane_bending_3:
        frequency: 109.18904608570234  # Hz
        damping_ratio: 0.013787928920446611  # -
      out_of_plane_bending_3:
        frequency: 110.72090790959659  # Hz
        damping_ratio: 0.0215277659485987  # -
      in_plane_bending_4:
        frequency: 122.85871095185968  # Hz
        damping_ratio: 0.01416336140583762  # -
      out_of_plane_bending_4:
        frequency: 130.94203009585448  # Hz
        damping_ratio: 0.021911365593102403  # -
      in_plane_bending_5:
        frequency: 135.62317561084316  # Hz
        damping_ratio: 0.01746053670987339  # -
      out_of_plane_bending_5:
        frequency: 142.71575988828505  # Hz
        damping_ratio: 0.025311899507874176  # -
      in_plane_bending_6:
        frequency: 147.67674220731595  # Hz
        damping_ratio: 0.02329898044207051  # -
      out_of_plane_bending_6:
        frequency: 152.4183835603335  # Hz
        damping_ratio: 0.03078958655634757  # -
      in_plane_bending_7:
        frequency: 159.6445815980243  # Hz
        damping_ratio: 0.0304597868387028  # -
      out_of_plane_bending_7:
        frequency: 162.6408631687713  # Hz
        damping_ratio: 0.03698475003780086  # -
  - pressure: 8e+05  # Pa
    modes:
      in_plane_rotation:
        frequency: 33.208166428847655  # Hz
        damping_ratio: 0.014814322834028127  # -
      out_of_plane_translation:
        frequency: 36.35672010661111  # Hz
        damping_ratio: 0.020549208213393597  # -
      out_of_plane_rotation:
        frequency: 38.68180455565544  # Hz
        damping_ratio: 0.02421557299966336  # -
      in_plane_translation:
        frequency: 70.89324452550306  # Hz
        damping_ratio: 0.020470943055189168  # -
      out_of_plane_bending_2:
        frequency: 72.45280543509558  # Hz
        damping_ratio: 0.02443126379447736  # -
      in_plane_bending_2:
        frequency: 92.43303114330449  # Hz
        damping_ratio: 0.016622505316207528  # -
      in_plane_bending_3:
        frequency: 106.847649118794  # Hz
        damping_ratio: 0.01421660002663378  # -
      out_of_plane_bending_3:
        frequency: 108.75160122236984  # Hz
        damping_ratio: 0.021978172650078193  # -
      in_plane_bending_4:
        frequency: 120.13326433122772  # Hz
        damping_ratio: 0.014607154345228003  # -
      out_of_plane_bending_4:
        frequency: 128.500567743961  # Hz
        damping_ratio: 0.022433264677946003  # -
      in_plane_bending_5:
        frequency: 132.6872109665576  # Hz
        damping_ratio: 0.017946333278554123  # -
      out_of_plane_bending_5:
        frequency: 140.11316944525467  # Hz
        damping_ratio: 0.02593341004028168  # -
      in_plane_bending_6:
        frequency: 144.72335577091516  # Hz
        damping_ratio: 0.023810619118043004  # -
      out_of_plane_bending_6:
        frequency: 149.844574303248  # Hz
        damping_ratio: 0.03147815701178153  # -
      in_plane_bending_7:
        frequency: 156.8228498870963  # Hz
        damping_ratio: 0.030933059599921015  # -
      out_of_plane_bending_7:
        frequency: 160.1979436932411  # Hz
        damping_ratio: 0.037650699995727004  # -
static:
  - pressure: 850000.0  # Pa
    flat:
      deflection: [0.010027109112517344, 0.017870743835374535, 0.023332847142331088, 0.028530986992510266, 0.03349448869463973, 0.03781943374339041]  # m
      fz: [9584.49297993296, 19487.29222123021, 26642.689793178895, 33663.569572063934, 40703.8474441131, 47071.5115845875]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010027109112517344, 0.019286994631050255, 0.025297686394722914, 0.030829727818790478, 0.03653895331544861, 0.043165558099168375]  # m
      fz: [5586.367092066549, 12758.62903711333, 17709.938040072873, 22171.689310245347, 26612.13537971463, 31378.447983874306]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010027109112517344, 0.018591182538744977, 0.02359928207742292, 0.028123501644229828, 0.03254277503677951, 0.03693186418128187]  # m
      fz: [5954.129381867742, 13568.970477089366, 18369.873415963935, 22775.038628577266, 27100.97062860752, 31383.521481185893]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.009687317127796032, 0.02143044307452959, 0.02715317177048459, 0.03203048732794695, 0.036694082156321195, 0.04111234835742439]  # m
      fz: [6666.328997558814, 20366.232386607866, 27874.43374765786, 34466.01497334617, 40901.99968289011, 47074.93645953629]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.009687317127796032, 0.02411796958968608, 0.030646402560836426, 0.03629626753510653, 0.04200423978571183, 0.04653363310801724]  # m
      fz: [3714.5105872627246, 13561.632451139823, 18516.5863832352, 22775.522943631528, 27033.624353410283, 31379.477232236648]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.010027109112517344, 0.017870743835374535, 0.023332847142331088, 0.028530986992510266, 0.03349448869463973, 0.03781943374339041]  # m
        fz: [9584.49297993296, 19487.29222123021, 26642.689793178895, 33663.569572063934, 40703.8474441131, 47071.5115845875]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.010027109112517344, 0.017870743835374535, 0.023332847142331088, 0.028530986992510266, 0.03349448869463973, 0.03781943374339041]  # m
        fz: [10063.71762892961, 20461.656832291723, 27974.824282837842, 35346.748050667135, 42739.03981631876, 49425.087163816876]  # N
    lateral_stiffness: 615459.1709930982  # N/m
    longitudinal_stiffness: 1005325.8502952791  # N/m
    torsional_stiffness: 21652.91108207804  # N m/rad
    footprint:
      length: 0.2405377381255761  # m
      width: 0.2693502656819484  # m
  - pressure: 8e+05  # Pa
    flat:
      deflection: [0.010023080398603576, 0.01816939038318037, 0.02391420234191776, 0.02938547059360958, 0.03459346032217587, 0.03909758258666084]  # m
      fz: [9295.731758746075, 19182.56237502284, 26413.009313733455, 33527.40359342112, 40683.70338440183, 47076.1496603222]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010023080398603576, 0.019481504182293885, 0.025700572535983818, 0.03149032214417229, 0.03755242187237663, 0.0447960188377519]  # m
      fz: [5487.7988689988515, 12620.78355786321, 17566.92140661227, 22031.601742318584, 26483.541792910753, 31380.444428978673]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010023080398603576, 0.01880560723277768, 0.023996273198661364, 0.028716873399583173, 0.033368514016223476, 0.038024219608744025]  # m
      fz: [5831.651411300579, 13426.384573517797, 18242.12270664802, 22664.820308726816, 27041.749357044268, 31380.981824771035]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.009685334958301718, 0.02185934984248833, 0.02783870784280664, 0.03295502695964839, 0.0378512304013493, 0.042500359951070876]  # m
      fz: [6461.634175194463, 20159.75807044834, 27704.42049511575, 34350.74018109123, 40834.15450146859, 47071.49912518775]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.009685334958301718, 0.024410736349848743, 0.031185499624624982, 0.03711551124643118, 0.04317667586513686, 0.0477012895711636]  # m
      fz: [3648.1449127042424, 13412.22738233482, 18367.862683232004, 22642.54684338578, 27056.191712728767, 31379.691275305995]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.010023080398603576, 0.01816939038318037, 0.02391420234191776, 0.02938547059360958, 0.03459346032217587, 0.03909758258666084]  # m
        fz: [9295.731758746075, 19182.56237502284, 26413.009313733455, 33527.40359342112, 40683.70338440183, 47076.1496603222]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.010023080398603576, 0.01816939038318037, 0.02391420234191776, 0.02938547059360958, 0.03459346032217587, 0.03909758258666084]  # m
        fz: [9760.518346683379, 20141.690493773982, 27733.65977942013, 35203.77377309218, 42717.888553621924, 49429.95714333831]  # N
    lateral_stiffness: 603170.65584049  # N/m
    longitudinal_stiffness: 987824.6630411841  # N/m
    torsional_stiffness: 22908.18273796015  # N m/rad
    footprint:
      length: 0.2410425559741075  # m
      width: 0.2688127956538272  # m
operating:
  nominal_pressure: 850000.0  # Pa
  nominal_load: 31381.0  # N
  ambient_temperature: 293.15  # K
discretization:
  belt_segments: 100
  contact_lines: 26
  contact_spacing: 0.002  # m
  contact_placement: parallel
  random_seed: 1
  max_rim_rotation_per_step: 0.017453292519943295  # rad
provenance:
  tool: "fetire-calc run"
  version: "0.1.0"
  date: "2026-12-18"
  inputs:
    - path: "designs/315_80R22.5/design.yaml"
      sha256: "3befc95a02311e6f6abc4e133c56f85b817c88fc42904668e33336c3f7cd32aa"
    - path: "templates/truck_bus.yaml"
      sha256: "cd602b75ce2600bcffd870fc578d2017e51709d9b9001c6aaa85aeebadba3409"
  assumed: ["geometry.rolling_circumference", "mass.belt_fraction", "friction.adhesion", "friction.sliding", "static[0].rolling", "static[1].rolling"]
  notes: "Computed by the FTire/calc cycle from the FE tire (FETire) of the design: mesh 144 x 27, 28080 DOF, at 8.5 bar and 8 bar. Computed: mass.total (FE mesh), modal (FETire/modal, named modes, modal strain energy damping), static flat, cleat_transversal, cleat_longitudinal, camber_flat, camber_cleat (FETire/static, load control), lateral/longitudinal/torsional stiffness (secant over the tangential travel at the nominal load, mu = 3), footprint (node extents at the nominal load). From the design: geometry, rim, tread, operating. Assumed (not computed): rolling_circumference = 2 pi (R_free - d_nom / 3); belt profile flat; belt_fraction 0.7; friction tables (mu 1.0 as the FE vertical cases); rolling curves = the static flat curve x 1.00 at 10 km/h and x 1.05 at 100 km/h."
