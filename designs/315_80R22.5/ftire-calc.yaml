# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "315/80 R22.5 156/150L"
  name: "generic 315/80 R22.5 156/150L steer-axle tire built from the truck_bus template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 3.33147277767585  # m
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
  total: 59.32204284468853  # kg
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
        frequency: 33.960160266431814  # Hz
        damping_ratio: 0.014311756891133842  # -
      out_of_plane_translation:
        frequency: 38.73512883051658  # Hz
        damping_ratio: 0.025198649537617385  # -
      out_of_plane_rotation:
        frequency: 40.996604163813736  # Hz
        damping_ratio: 0.028210820300964563  # -
      in_plane_translation:
        frequency: 72.7524415259423  # Hz
        damping_ratio: 0.020954215444061633  # -
      out_of_plane_bending_2:
        frequency: 74.55934568088664  # Hz
        damping_ratio: 0.025111498813643045  # -
      in_plane_bending_2:
        frequency: 94.9114227660984  # Hz
        damping_ratio: 0.016631392358071227  # -
      in_plane_bending_3:
        frequency: 109.98727132746252  # Hz
        damping_ratio: 0.014006472551442986  # -
      out_of_plane_bending_3:
        frequency: 111.93002427432954  # Hz
        damping_ratio: 0.021933947999929346  # -
      in_plane_bending_4:
        frequency: 124.40235756179307  # Hz
        damping_ratio: 0.014411376163521976  # -
      out_of_plane_bending_4:
        frequency: 133.392553780395  # Hz
        damping_ratio: 0.022325131656289257  # -
      in_plane_bending_5:
        frequency: 138.87442176676754  # Hz
        damping_ratio: 0.017766603655717823  # -
      out_of_plane_bending_5:
        frequency: 147.34648984049468  # Hz
        damping_ratio: 0.025793681172660576  # -
      in_plane_bending_6:
        frequency: 153.8737069748155  # Hz
        damping_ratio: 0.023357834720956698  # -
      out_of_plane_bending_6:
        frequency: 160.30856183886314  # Hz
        damping_ratio: 0.031012303580004  # -
      in_plane_bending_7:
        frequency: 169.91341351842826  # Hz
        damping_ratio: 0.029752239472558298  # -
      out_of_plane_bending_7:
        frequency: 174.680913544177  # Hz
        damping_ratio: 0.036433746167988196  # -
  - pressure: 8e+05  # Pa
    modes:
      in_plane_rotation:
        frequency: 33.20258543735521  # Hz
        damping_ratio: 0.014887216734005306  # -
      out_of_plane_translation:
        frequency: 38.045611783389894  # Hz
        damping_ratio: 0.02544669716812046  # -
      out_of_plane_rotation:
        frequency: 40.31284515358701  # Hz
        damping_ratio: 0.02880893866601952  # -
      in_plane_translation:
        frequency: 71.4974819155541  # Hz
        damping_ratio: 0.021503676208069825  # -
      out_of_plane_bending_2:
        frequency: 73.3964339516267  # Hz
        damping_ratio: 0.025653237030472235  # -
      in_plane_bending_2:
        frequency: 93.07557548219636  # Hz
        damping_ratio: 0.017113775904051106  # -
      in_plane_bending_3:
        frequency: 107.64720185293893  # Hz
        damping_ratio: 0.014447538126273859  # -
      out_of_plane_bending_3:
        frequency: 109.974072972633  # Hz
        damping_ratio: 0.02239925266543445  # -
      in_plane_bending_4:
        frequency: 121.67199494809694  # Hz
        damping_ratio: 0.014864930858553364  # -
      out_of_plane_bending_4:
        frequency: 130.95795870328493  # Hz
        damping_ratio: 0.022851721945501145  # -
      in_plane_bending_5:
        frequency: 135.9321167939706  # Hz
        damping_ratio: 0.01826436346820322  # -
      out_of_plane_bending_5:
        frequency: 144.76137659213387  # Hz
        damping_ratio: 0.026413623235066387  # -
      in_plane_bending_6:
        frequency: 150.91544044235596  # Hz
        damping_ratio: 0.023873803673049834  # -
      out_of_plane_bending_6:
        frequency: 157.77637878227338  # Hz
        damping_ratio: 0.03168392394339221  # -
      in_plane_bending_7:
        frequency: 167.08568574372413  # Hz
        damping_ratio: 0.030212653513653195  # -
      out_of_plane_bending_7:
        frequency: 172.30286804972312  # Hz
        damping_ratio: 0.03706667431179739  # -
static:
  - pressure: 850000.0  # Pa
    flat:
      deflection: [0.010026956863826935, 0.017796519884435192, 0.02319214487225451, 0.028311328506890276, 0.03324838179784878, 0.03754957582942204]  # m
      fz: [9657.0046472152, 19560.7132828281, 26713.251719362826, 33664.20177254275, 40703.96423766175, 47071.51432164526]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010026956863826935, 0.019214364125125782, 0.025139309799793896, 0.030673121182161003, 0.03626034698262621, 0.042590864841668054]  # m
      fz: [5622.471083972281, 12818.406519366223, 17700.78703607122, 22231.70196652645, 26643.281266535905, 31380.853559742554]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010026956863826935, 0.018546137732219435, 0.02352776025375862, 0.0280320144652834, 0.032433786473503964, 0.03680855817423176]  # m
      fz: [5979.4531527513245, 13586.95069690921, 18379.931702193062, 22780.36786988728, 27102.477437700843, 31383.749292509787]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.00968697976291945, 0.021218194066155695, 0.026936821551075622, 0.03178117609417312, 0.03638511019346256, 0.040704183018633315]  # m
      fz: [6771.012884766218, 20277.880235371544, 27843.80297942169, 34472.34731203372, 40923.580103371096, 47073.610125733125]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.00968697976291945, 0.02397514959085411, 0.03039304968946134, 0.035928878136965145, 0.0415075047888607, 0.04619952977052048]  # m
      fz: [3747.014015439284, 13627.928809819083, 18576.268877063918, 22822.62649209736, 26999.271327791128, 31379.468107387715]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.010026956863826935, 0.017796519884435192, 0.02319214487225451, 0.028311328506890276, 0.03324838179784878, 0.03754957582942204]  # m
        fz: [9657.0046472152, 19560.7132828281, 26713.251719362826, 33664.20177254275, 40703.96423766175, 47071.51432164526]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.010026956863826935, 0.017796519884435192, 0.02319214487225451, 0.028311328506890276, 0.03324838179784878, 0.03754957582942204]  # m
        fz: [10139.854879575962, 20538.748946969507, 28048.914305330967, 35347.41186116989, 42739.162449544834, 49425.09003772753]  # N
    lateral_stiffness: 658010.5670359306  # N/m
    longitudinal_stiffness: 1004876.6979445601  # N/m
    torsional_stiffness: 21445.809900895267  # N m/rad
    footprint:
      length: 0.21708910056511746  # m
      width: 0.2414636276246585  # m
  - pressure: 8e+05  # Pa
    flat:
      deflection: [0.010022936659321963, 0.018087282059089674, 0.023756445133489647, 0.029142502914654134, 0.034333340150722425, 0.03879593813064492]  # m
      fz: [9371.294367219376, 19261.262248484512, 26484.350303421434, 33516.66008861841, 40701.1828481324, 47071.495666891606]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010022936659321963, 0.019402410034262317, 0.025534607129057488, 0.03131893012474162, 0.03722012200565239, 0.044147281397607395]  # m
      fz: [5525.792305695884, 12677.684488514875, 17561.29555785349, 22106.639680575638, 26520.132893292102, 31380.829397701003]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010022936659321963, 0.01875587748814129, 0.02391722179597553, 0.028615624527341087, 0.03324780428437986, 0.03788710901201433]  # m
      fz: [5858.513628077967, 13445.277541313271, 18252.599049654655, 22670.24319479474, 27038.04710665909, 31380.980578715582]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.00968500795138124, 0.021635572956723338, 0.02760766871818817, 0.03268416111921133, 0.0375052057952084, 0.04204873048584575]  # m
      fz: [6565.410126310808, 20072.242398736405, 27677.440001429706, 34366.521861340996, 40855.8861277053, 47071.523659881386]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.00968500795138124, 0.024259609492001177, 0.030913225207841476, 0.036719205204206344, 0.042635211610952434, 0.04735642129821421]  # m
      fz: [3681.353435071314, 13482.773237673497, 18430.019868977633, 22693.15413740827, 26957.245541199587, 31379.699565606916]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.010022936659321963, 0.018087282059089674, 0.023756445133489647, 0.029142502914654134, 0.034333340150722425, 0.03879593813064492]  # m
        fz: [9371.294367219376, 19261.262248484512, 26484.350303421434, 33516.66008861841, 40701.1828481324, 47071.495666891606]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.010022936659321963, 0.018087282059089674, 0.023756445133489647, 0.029142502914654134, 0.034333340150722425, 0.03879593813064492]  # m
        fz: [9839.859085580345, 20224.32536090874, 27808.567818592506, 35192.49309304933, 42736.24199053902, 49425.07045023619]  # N
    lateral_stiffness: 647833.0910401912  # N/m
    longitudinal_stiffness: 983409.2330031096  # N/m
    torsional_stiffness: 22676.59769856157  # N m/rad
    footprint:
      length: 0.24112075479749978  # m
      width: 0.24131198501851298  # m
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
      sha256: "60a3f00f717b4a64670ef4cc75b760edd094511a1ea862ede807ad3822027f79"
    - path: "templates/truck_bus.yaml"
      sha256: "cd602b75ce2600bcffd870fc578d2017e51709d9b9001c6aaa85aeebadba3409"
  assumed: ["geometry.rolling_circumference", "mass.belt_fraction", "friction.adhesion", "friction.sliding", "static[0].rolling", "static[1].rolling"]
  notes: "Computed by the FTire/calc cycle from the FE tire (FETire) of the design: mesh 144 x 25, 27216 DOF, at 8.5 bar and 8 bar. Computed: mass.total (FE mesh), modal (FETire/modal, named modes, modal strain energy damping), static flat, cleat_transversal, cleat_longitudinal, camber_flat, camber_cleat (FETire/static, load control), lateral/longitudinal/torsional stiffness (secant over the tangential travel at the nominal load, mu = 3), footprint (node extents at the nominal load). From the design: geometry, rim, tread, operating. Assumed (not computed): rolling_circumference = 2 pi (R_free - d_nom / 3); belt profile flat; belt_fraction 0.7; friction tables (mu 1.0 as the FE vertical cases); rolling curves = the static flat curve x 1.00 at 10 km/h and x 1.05 at 100 km/h."
