# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "315/80 R22.5 156/150L"
  name: "generic 315/80 R22.5 156/150L steer-axle tire built from the truck_bus template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 3.331448484693462  # m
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
        frequency: 33.96016026647929  # Hz
        damping_ratio: 0.01431175689103658  # -
      out_of_plane_translation:
        frequency: 38.73512883064422  # Hz
        damping_ratio: 0.025198649537533105  # -
      out_of_plane_rotation:
        frequency: 40.99660416391201  # Hz
        damping_ratio: 0.028210820300968272  # -
      in_plane_translation:
        frequency: 72.7524415259769  # Hz
        damping_ratio: 0.020954215444027587  # -
      out_of_plane_bending_2:
        frequency: 74.55934568093699  # Hz
        damping_ratio: 0.02511149881362513  # -
      in_plane_bending_2:
        frequency: 94.9114227661321  # Hz
        damping_ratio: 0.01663139235806394  # -
      in_plane_bending_3:
        frequency: 109.9872713274965  # Hz
        damping_ratio: 0.014006472551433285  # -
      out_of_plane_bending_3:
        frequency: 111.93002427436893  # Hz
        damping_ratio: 0.02193394799991934  # -
      in_plane_bending_4:
        frequency: 124.40235756183078  # Hz
        damping_ratio: 0.014411376163515979  # -
      out_of_plane_bending_4:
        frequency: 133.39255378044015  # Hz
        damping_ratio: 0.022325131656276163  # -
      in_plane_bending_5:
        frequency: 138.87442176680494  # Hz
        damping_ratio: 0.017766603655708643  # -
      out_of_plane_bending_5:
        frequency: 147.34648984054087  # Hz
        damping_ratio: 0.025793681172643693  # -
      in_plane_bending_6:
        frequency: 153.87370697485963  # Hz
        damping_ratio: 0.023357834720942987  # -
      out_of_plane_bending_6:
        frequency: 160.30856183891652  # Hz
        damping_ratio: 0.03101230357998212  # -
      in_plane_bending_7:
        frequency: 169.91341351847845  # Hz
        damping_ratio: 0.029752239472540916  # -
      out_of_plane_bending_7:
        frequency: 174.6809135442338  # Hz
        damping_ratio: 0.03643374616796406  # -
  - pressure: 8e+05  # Pa
    modes:
      in_plane_rotation:
        frequency: 33.202585437321666  # Hz
        damping_ratio: 0.014887216734087374  # -
      out_of_plane_translation:
        frequency: 38.04561178339122  # Hz
        damping_ratio: 0.02544669716806454  # -
      out_of_plane_rotation:
        frequency: 40.31284515359354  # Hz
        damping_ratio: 0.02880893866591958  # -
      in_plane_translation:
        frequency: 71.49748191555177  # Hz
        damping_ratio: 0.02150367620806095  # -
      out_of_plane_bending_2:
        frequency: 73.3964339516329  # Hz
        damping_ratio: 0.025653237030455904  # -
      in_plane_bending_2:
        frequency: 93.0755754822063  # Hz
        damping_ratio: 0.017113775904047855  # -
      in_plane_bending_3:
        frequency: 107.64720185294925  # Hz
        damping_ratio: 0.014447538126270741  # -
      out_of_plane_bending_3:
        frequency: 109.974072972642  # Hz
        damping_ratio: 0.022399252665429695  # -
      in_plane_bending_4:
        frequency: 121.67199494810865  # Hz
        damping_ratio: 0.014864930858554516  # -
      out_of_plane_bending_4:
        frequency: 130.95795870329897  # Hz
        damping_ratio: 0.02285172194549686  # -
      in_plane_bending_5:
        frequency: 135.93211679398388  # Hz
        damping_ratio: 0.0182643634682005  # -
      out_of_plane_bending_5:
        frequency: 144.76137659214928  # Hz
        damping_ratio: 0.02641362323506071  # -
      in_plane_bending_6:
        frequency: 150.91544044237384  # Hz
        damping_ratio: 0.023873803673043467  # -
      out_of_plane_bending_6:
        frequency: 157.77637878229532  # Hz
        damping_ratio: 0.0316839239433868  # -
      in_plane_bending_7:
        frequency: 167.0856857437448  # Hz
        damping_ratio: 0.03021265351364821  # -
      out_of_plane_bending_7:
        frequency: 172.3028680497465  # Hz
        damping_ratio: 0.037066674311790476  # -
static:
  - pressure: 850000.0  # Pa
    flat:
      deflection: [0.01002695686382693, 0.017796408738294037, 0.02320203353307708, 0.028323156132429347, 0.03326026099725455, 0.037554684329722345]  # m
      fz: [9657.114453457043, 19547.212167165166, 26711.063379631363, 33664.446593925495, 40708.25618370015, 47071.509454522915]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.01002695686382693, 0.019214364124054598, 0.025139309799905342, 0.03067312118132634, 0.03626034698257234, 0.04258559277555727]  # m
      fz: [5622.471084510365, 12818.406518114307, 17700.787036481972, 22231.701965859607, 26643.28126644274, 31380.984603698074]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.01002695686382693, 0.018546112409021372, 0.023527715102732626, 0.028031962865010047, 0.032433733232851765, 0.03680879330596482]  # m
      fz: [5979.467539962255, 13586.966145497736, 18379.934065251808, 22780.36634990856, 27102.471149088626, 31381.130659980565]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.009686979762919464, 0.021218211706150757, 0.02693716505557977, 0.03178131760858944, 0.0363852727475246, 0.04070189013848411]  # m
      fz: [6771.004016703745, 20277.376389155033, 27843.977200587797, 34472.2605194001, 40923.49347936771, 47071.11451151963]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.009686979762919464, 0.02397514959085286, 0.030393049688833884, 0.035928878134140564, 0.04150750479007687, 0.0461981466571422]  # m
      fz: [3747.0140154395804, 13627.928810438085, 18576.26887857868, 22822.626489927585, 26999.346009336936, 31378.984885211798]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.01002695686382693, 0.017796408738294037, 0.02320203353307708, 0.028323156132429347, 0.03326026099725455, 0.037554684329722345]  # m
        fz: [9657.114453457043, 19547.212167165166, 26711.063379631363, 33664.446593925495, 40708.25618370015, 47071.509454522915]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.01002695686382693, 0.017796408738294037, 0.02320203353307708, 0.028323156132429347, 0.03326026099725455, 0.037554684329722345]  # m
        fz: [10139.970176129895, 20524.572775523426, 28046.616548612932, 35347.66892362177, 42743.668992885156, 49425.08492724906]  # N
    lateral_stiffness: 657930.068652054  # N/m
    longitudinal_stiffness: 1004644.1468942472  # N/m
    torsional_stiffness: 21432.823784717486  # N m/rad
    footprint:
      length: 0.21708904228409565  # m
      width: 0.2414785283229576  # m
  - pressure: 8e+05  # Pa
    flat:
      deflection: [0.01002293665932196, 0.01808718939741455, 0.023756602970503377, 0.02914287342687119, 0.034333776450304186, 0.03879241203819103]  # m
      fz: [9371.380609510252, 19260.919691131272, 26484.121847794682, 33516.63381541191, 40701.19510445008, 47067.452786267015]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.01002293665932196, 0.01940241003317516, 0.02553460712873324, 0.031318930124531165, 0.03722012200554481, 0.04414137989670406]  # m
      fz: [5525.792306223582, 12677.684487653296, 17561.295557594818, 22106.639680408873, 26520.132901698304, 31380.977505280374]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.01002293665932196, 0.01875587748814874, 0.023917221795981557, 0.028615624527345288, 0.03324780428438223, 0.037897854041421354]  # m
      fz: [5858.513628073897, 13445.277541316435, 18252.599049657365, 22670.243194796556, 27038.094903105706, 31380.65487772144]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.009685007951381245, 0.021670955602167412, 0.02765935105710281, 0.032728778577492616, 0.037536438892611004, 0.042062293588966695]  # m
      fz: [6548.7253295287455, 20063.1998655177, 27693.470120506754, 34383.09918015442, 40865.22749698763, 47069.94285233978]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.009685007951381245, 0.024259609492064002, 0.030913225205778706, 0.03671920520349513, 0.042635211611845615, 0.0473547670106474]  # m
      fz: [3681.3534350573095, 13482.773239714988, 18430.0198684779, 22693.15413696319, 26957.36527547109, 31378.495469363]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.01002293665932196, 0.01808718939741455, 0.023756602970503377, 0.02914287342687119, 0.034333776450304186, 0.03879241203819103]  # m
        fz: [9371.380609510252, 19260.919691131272, 26484.121847794682, 33516.63381541191, 40701.19510445008, 47067.452786267015]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.01002293665932196, 0.01808718939741455, 0.023756602970503377, 0.02914287342687119, 0.034333776450304186, 0.03879241203819103]  # m
        fz: [9839.949639985765, 20223.965675687836, 27808.32794018442, 35192.4655061825, 42736.25485967259, 49420.82542558037]  # N
    lateral_stiffness: 648090.6456646136  # N/m
    longitudinal_stiffness: 983888.7852152663  # N/m
    torsional_stiffness: 22694.247173480828  # N m/rad
    footprint:
      length: 0.24111791340307873  # m
      width: 0.24129918062849826  # m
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
  date: "2026-12-17"
  inputs:
    - path: "designs/315_80R22.5/design.yaml"
      sha256: "60a3f00f717b4a64670ef4cc75b760edd094511a1ea862ede807ad3822027f79"
    - path: "templates/truck_bus.yaml"
      sha256: "cd602b75ce2600bcffd870fc578d2017e51709d9b9001c6aaa85aeebadba3409"
  assumed: ["geometry.rolling_circumference", "mass.belt_fraction", "friction.adhesion", "friction.sliding", "static[0].rolling", "static[1].rolling"]
  notes: "Computed by the FTire/calc cycle from the FE tire (FETire) of the design: mesh 144 x 25, 27216 DOF, at 8.5 bar and 8 bar. Computed: mass.total (FE mesh), modal (FETire/modal, named modes, modal strain energy damping), static flat, cleat_transversal, cleat_longitudinal, camber_flat, camber_cleat (FETire/static, load control), lateral/longitudinal/torsional stiffness (secant over the tangential travel at the nominal load, mu = 3), footprint (node extents at the nominal load). From the design: geometry, rim, tread, operating. Assumed (not computed): rolling_circumference = 2 pi (R_free - d_nom / 3); belt profile flat; belt_fraction 0.7; friction tables (mu 1.0 as the FE vertical cases); rolling curves = the static flat curve x 1.00 at 10 km/h and x 1.05 at 100 km/h."
