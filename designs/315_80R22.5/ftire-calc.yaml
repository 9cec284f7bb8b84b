# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "315/80 R22.5 156/150L"
  name: "generic 315/80 R22.5 156/150L steer-axle tire built from the truck_bus template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 3.331472777490122  # m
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
        frequency: 33.96016026692665  # Hz
        damping_ratio: 0.014311756890592033  # -
      out_of_plane_translation:
        frequency: 38.73512883096247  # Hz
        damping_ratio: 0.025198649537817423  # -
      out_of_plane_rotation:
        frequency: 40.996604164466554  # Hz
        damping_ratio: 0.028210820300667516  # -
      in_plane_translation:
        frequency: 72.75244152620239  # Hz
        damping_ratio: 0.020954215443784698  # -
      out_of_plane_bending_2:
        frequency: 74.55934568159576  # Hz
        damping_ratio: 0.025111498813292353  # -
      in_plane_bending_2:
        frequency: 94.91142276641737  # Hz
        damping_ratio: 0.016631392357889345  # -
      in_plane_bending_3:
        frequency: 109.9872713278731  # Hz
        damping_ratio: 0.014006472551275849  # -
      out_of_plane_bending_3:
        frequency: 111.93002427509717  # Hz
        damping_ratio: 0.021933947999629104  # -
      in_plane_bending_4:
        frequency: 124.40235756228059  # Hz
        damping_ratio: 0.014411376163326712  # -
      out_of_plane_bending_4:
        frequency: 133.39255378121925  # Hz
        damping_ratio: 0.02232513165595607  # -
      in_plane_bending_5:
        frequency: 138.87442176729527  # Hz
        damping_ratio: 0.01776660365545205  # -
      out_of_plane_bending_5:
        frequency: 147.34648984129709  # Hz
        damping_ratio: 0.025793681172258987  # -
      in_plane_bending_6:
        frequency: 153.87370697530767  # Hz
        damping_ratio: 0.02335783472063888  # -
      out_of_plane_bending_6:
        frequency: 160.3085618395463  # Hz
        damping_ratio: 0.03101230357957456  # -
      in_plane_bending_7:
        frequency: 169.9134135188028  # Hz
        damping_ratio: 0.029752239472249604  # -
      out_of_plane_bending_7:
        frequency: 174.6809135446622  # Hz
        damping_ratio: 0.03643374616761473  # -
  - pressure: 8e+05  # Pa
    modes:
      in_plane_rotation:
        frequency: 33.202585437478376  # Hz
        damping_ratio: 0.014887216733804033  # -
      out_of_plane_translation:
        frequency: 38.04561178365618  # Hz
        damping_ratio: 0.02544669716760529  # -
      out_of_plane_rotation:
        frequency: 40.312845154015235  # Hz
        damping_ratio: 0.028808938665291228  # -
      in_plane_translation:
        frequency: 71.49748191559524  # Hz
        damping_ratio: 0.0215036762079766  # -
      out_of_plane_bending_2:
        frequency: 73.39643395201287  # Hz
        damping_ratio: 0.02565323703018663  # -
      in_plane_bending_2:
        frequency: 93.07557548224614  # Hz
        damping_ratio: 0.0171137759039755  # -
      in_plane_bending_3:
        frequency: 107.64720185300307  # Hz
        damping_ratio: 0.014447538126209424  # -
      out_of_plane_bending_3:
        frequency: 109.97407297293046  # Hz
        damping_ratio: 0.022399252665280447  # -
      in_plane_bending_4:
        frequency: 121.67199494818361  # Hz
        damping_ratio: 0.014864930858483907  # -
      out_of_plane_bending_4:
        frequency: 130.9579587035443  # Hz
        damping_ratio: 0.02285172194536078  # -
      in_plane_bending_5:
        frequency: 135.93211679407912  # Hz
        damping_ratio: 0.018264363468121256  # -
      out_of_plane_bending_5:
        frequency: 144.76137659235863  # Hz
        damping_ratio: 0.026413623234919855  # -
      in_plane_bending_6:
        frequency: 150.91544044244284  # Hz
        damping_ratio: 0.023873803672960915  # -
      out_of_plane_bending_6:
        frequency: 157.77637878243362  # Hz
        damping_ratio: 0.031683923943242605  # -
      in_plane_bending_7:
        frequency: 167.085685743763  # Hz
        damping_ratio: 0.03021265351359512  # -
      out_of_plane_bending_7:
        frequency: 172.30286804980173  # Hz
        damping_ratio: 0.03706667431166791  # -
static:
  - pressure: 850000.0  # Pa
    flat:
      deflection: [0.010026956863827036, 0.01779651983989246, 0.023192144961332886, 0.028311328640674965, 0.03324838183966472, 0.037549575451776215]  # m
      fz: [9657.00469122063, 19560.71309309564, 26713.251663813495, 33664.201861211164, 40703.96426371041, 47071.51436685789]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010026956863827036, 0.019214363969775095, 0.025139310028274922, 0.030673120938759683, 0.03626034695610967, 0.0425908648039411]  # m
      fz: [5622.471162009588, 12818.406151978234, 17700.78730524276, 22231.70177052039, 26643.28133984578, 31380.85353508893]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010026956863827036, 0.01854613767581012, 0.023527760209070235, 0.028032014473032135, 0.0324337873729524, 0.036808558308351474]  # m
      fz: [5979.4531847999415, 13586.95067153441, 18379.93165112408, 22780.36728028337, 27102.478338997305, 31383.749320099836]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.00968697976291996, 0.021218193969029783, 0.026936821498312807, 0.03178117599580312, 0.036385110137172355, 0.04070418296336614]  # m
      fz: [6771.012933594447, 20277.880122533566, 27843.802991682394, 34472.34723947776, 40923.58008626918, 47073.6101630448]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.00968697976291996, 0.023975149921674408, 0.03039304989341517, 0.03592887818013634, 0.04150750455193153, 0.04619952974663603]  # m
      fz: [3747.0139390423465, 13627.929033195313, 18576.269071286417, 22822.626681982274, 26999.271162385085, 31379.468071204556]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.010026956863827036, 0.01779651983989246, 0.023192144961332886, 0.028311328640674965, 0.03324838183966472, 0.037549575451776215]  # m
        fz: [9657.00469122063, 19560.71309309564, 26713.251663813495, 33664.201861211164, 40703.96426371041, 47071.51436685789]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.010026956863827036, 0.01779651983989246, 0.023192144961332886, 0.028311328640674965, 0.03324838183966472, 0.037549575451776215]  # m
        fz: [10139.854925781663, 20538.748747750426, 28048.91424700417, 35347.41195427172, 42739.16247689594, 49425.09008520078]  # N
    lateral_stiffness: 658003.1472644812  # N/m
    longitudinal_stiffness: 1004876.6964870751  # N/m
    torsional_stiffness: 21445.80407863645  # N m/rad
    footprint:
      length: 0.2170891005612161  # m
      width: 0.24146362729677404  # m
  - pressure: 8e+05  # Pa
    flat:
      deflection: [0.010022936659322005, 0.01808728191056574, 0.023756444884041886, 0.029142502755755983, 0.034333340050867675, 0.03879593804518073]  # m
      fz: [9371.294505452719, 19261.262345967232, 26484.35019050181, 33516.660039446324, 40701.182836879445, 47071.49613010842]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010022936659322005, 0.01940241037119126, 0.025534606754889777, 0.031318930252203, 0.03722012199506708, 0.044147281251100685]  # m
      fz: [5525.792142151528, 12677.685155989117, 17561.295319670426, 22106.639856623406, 26520.132988389872, 31380.829402240044]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010022936659322005, 0.01875587753437903, 0.023917221777030456, 0.02861562452601687, 0.033247804273615136, 0.03788710911109304]  # m
      fz: [5858.513602850187, 13445.277619145369, 18252.59904898922, 22670.243211319823, 27038.047117627255, 31380.980684294707]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.009685007951381564, 0.021635572941319736, 0.027607668707582706, 0.032684161154994444, 0.03750520587516182, 0.04204873052165683]  # m
      fz: [6565.410133593273, 20072.24238475277, 27677.439945854065, 34366.521824828174, 40855.88602825661, 47071.523662193336]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.009685007951381564, 0.02425960358384029, 0.030913222032827262, 0.036719202739005405, 0.04263521065641359, 0.047356421310049766]  # m
      fz: [3681.354752329183, 13482.768919965954, 18430.01777756708, 22693.152353806312, 26957.244755332613, 31379.699617652088]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.010022936659322005, 0.01808728191056574, 0.023756444884041886, 0.029142502755755983, 0.034333340050867675, 0.03879593804518073]  # m
        fz: [9371.294505452719, 19261.262345967232, 26484.35019050181, 33516.660039446324, 40701.182836879445, 47071.49613010842]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.010022936659322005, 0.01808728191056574, 0.023756444884041886, 0.029142502755755983, 0.034333340050867675, 0.03879593804518073]  # m
        fz: [9839.859230725355, 20224.325463265595, 27808.567700026902, 35192.49304141864, 42736.24197872342, 49425.07093661384]  # N
    lateral_stiffness: 647832.6718343372  # N/m
    longitudinal_stiffness: 983409.221818149  # N/m
    torsional_stiffness: 22676.597323831742  # N m/rad
    footprint:
      length: 0.24112075508790015  # m
      width: 0.24131198525307446  # m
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
