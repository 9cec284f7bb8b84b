# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "315/80 R22.5 156/150L"
  name: "generic 315/80 R22.5 156/150L steer-axle tire built from the truck_bus template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 3.331151896243224  # m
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
  total: 59.3663220754525  # kg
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
        frequency: 33.968631971950295  # Hz
        damping_ratio: 0.014230324220051981  # -
      out_of_plane_translation:
        frequency: 37.22108370334553  # Hz
        damping_ratio: 0.020663862379392307  # -
      out_of_plane_rotation:
        frequency: 39.63998813377572  # Hz
        damping_ratio: 0.02403789360961586  # -
      in_plane_translation:
        frequency: 72.37915014541423  # Hz
        damping_ratio: 0.020166192976281527  # -
      out_of_plane_bending_2:
        frequency: 73.9445006742294  # Hz
        damping_ratio: 0.02408466229981848  # -
      in_plane_bending_2:
        frequency: 94.54769468531805  # Hz
        damping_ratio: 0.016289536808616122  # -
      in_plane_bending_3:
        frequency: 109.5008847478466  # Hz
        damping_ratio: 0.01387174813918631  # -
      out_of_plane_bending_3:
        frequency: 111.16113730092158  # Hz
        damping_ratio: 0.021640486553154828  # -
      in_plane_bending_4:
        frequency: 123.25718104832066  # Hz
        damping_ratio: 0.014237547602960046  # -
      out_of_plane_bending_4:
        frequency: 131.53251638537975  # Hz
        damping_ratio: 0.02202843249829164  # -
      in_plane_bending_5:
        frequency: 136.14916627086927  # Hz
        damping_ratio: 0.017548242232861295  # -
      out_of_plane_bending_5:
        frequency: 143.43293535088011  # Hz
        damping_ratio: 0.025461261476811086  # -
      in_plane_bending_6:
        frequency: 148.37689329402625  # Hz
        damping_ratio: 0.02345139644601514  # -
      out_of_plane_bending_6:
        frequency: 153.28120695893531  # Hz
        damping_ratio: 0.031025632399210697  # -
      in_plane_bending_7:
        frequency: 160.59886597308372  # Hz
        damping_ratio: 0.03074124819295159  # -
      out_of_plane_bending_7:
        frequency: 163.73032850372553  # Hz
        damping_ratio: 0.03736352595397675  # -
  - pressure: 8e+05  # Pa
    modes:
      in_plane_rotation:
        frequency: 33.208935042326665  # Hz
        damping_ratio: 0.014806339323936615  # -
      out_of_plane_translation:
        frequency: 36.4974927464175  # Hz
        damping_ratio: 0.020795179057802673  # -
      out_of_plane_rotation:
        frequency: 38.91151806925717  # Hz
        damping_ratio: 0.0245083117994583  # -
      in_plane_translation:
        frequency: 71.10375425799452  # Hz
        damping_ratio: 0.02065564809010917  # -
      out_of_plane_bending_2:
        frequency: 72.74980583069146  # Hz
        damping_ratio: 0.024573687014303035  # -
      in_plane_bending_2:
        frequency: 92.69721777643012  # Hz
        damping_ratio: 0.016740442693203073  # -
      in_plane_bending_3:
        frequency: 107.15488526038125  # Hz
        damping_ratio: 0.014299977875330933  # -
      out_of_plane_bending_3:
        frequency: 109.18783384303671  # Hz
        damping_ratio: 0.022088927739195626  # -
      in_plane_bending_4:
        frequency: 120.52524415455798  # Hz
        damping_ratio: 0.014681141563371976  # -
      out_of_plane_bending_4:
        frequency: 129.08583450639736  # Hz
        damping_ratio: 0.022548592709489525  # -
      in_plane_bending_5:
        frequency: 133.2047247108133  # Hz
        damping_ratio: 0.018034253982253085  # -
      out_of_plane_bending_5:
        frequency: 140.82503464633913  # Hz
        damping_ratio: 0.026081880210663575  # -
      in_plane_bending_6:
        frequency: 145.41460152420842  # Hz
        damping_ratio: 0.023962996772297438  # -
      out_of_plane_bending_6:
        frequency: 150.70420092758062  # Hz
        damping_ratio: 0.03171384538081726  # -
      in_plane_bending_7:
        frequency: 157.77005870165831  # Hz
        damping_ratio: 0.031210249165841957  # -
      out_of_plane_bending_7:
        frequency: 161.2881946798081  # Hz
        damping_ratio: 0.03802578858930521  # -
static:
  - pressure: 850000.0  # Pa
    flat:
      deflection: [0.010027096938688562, 0.017855426403931694, 0.023304380593412347, 0.02848774216669207, 0.03343250678144504, 0.03774102135495082]  # m
      fz: [9599.401013915602, 19501.591423301317, 26655.593541747166, 33676.345327451316, 40710.210138289905, 47071.511762973234]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010027096938688562, 0.019273102726100125, 0.025270037135638558, 0.03078924884085296, 0.03648601324679591, 0.043092223208042714]  # m
      fz: [5593.252839257513, 12767.697693071794, 17716.706050554953, 22175.8373801591, 26615.405291564337, 31378.809327469888]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010027096938688562, 0.01858184764610167, 0.023583768965604664, 0.02810233826523147, 0.03251641516101926, 0.036900411192052465]  # m
      fz: [5959.379937970436, 13573.423163142434, 18373.179488736525, 22777.012400801224, 27101.94538642245, 31383.535653664847]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.009687399219674543, 0.02139932004949663, 0.027110427075804012, 0.031977117761118855, 0.03662972159043292, 0.041035342714017445]  # m
      fz: [6681.618091051265, 20370.653936028742, 27878.410573236793, 34469.399816083365, 40904.58870136698, 47074.49021841692]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.009687399219674543, 0.024087023944823215, 0.030608290193713052, 0.03625109861693039, 0.04194996385743132, 0.04647482977305933]  # m
      fz: [3721.5930598607847, 13559.511611437421, 18515.596881958798, 22775.84977012272, 27034.40147624401, 31379.35558201464]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.010027096938688562, 0.017855426403931694, 0.023304380593412347, 0.02848774216669207, 0.03343250678144504, 0.03774102135495082]  # m
        fz: [9599.401013915602, 19501.591423301317, 26655.593541747166, 33676.345327451316, 40710.210138289905, 47071.511762973234]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.010027096938688562, 0.017855426403931694, 0.023304380593412347, 0.02848774216669207, 0.03343250678144504, 0.03774102135495082]  # m
        fz: [10079.371064611381, 20476.670994466385, 27988.373218834528, 35360.16259382389, 42745.720645204405, 49425.087351121896]  # N
    lateral_stiffness: 620628.3262679357  # N/m
    longitudinal_stiffness: 1005879.1545027404  # N/m
    torsional_stiffness: 21701.86351453954  # N m/rad
    footprint:
      length: 0.24049594248243084  # m
      width: 0.2693092686060748  # m
  - pressure: 8e+05  # Pa
    flat:
      deflection: [0.010023067818649678, 0.018153286657269778, 0.023884325421511844, 0.029339941627490217, 0.03452766929370828, 0.03901103063232122]  # m
      fz: [9310.481280700184, 19196.539418254564, 26425.84948228129, 33540.63923445447, 40690.65985596233, 47071.50914669782]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010023067818649678, 0.01946708535747858, 0.025671768726880328, 0.031447928402337795, 0.03749647168217375, 0.0447203739755623]  # m
      fz: [5494.698683176984, 12629.872491439295, 17573.73881306848, 22035.879839230285, 26487.235632174303, 31380.438673591525]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010023067818649678, 0.0187957465536375, 0.023979925024490666, 0.028694594176494486, 0.03334076968214008, 0.037991045260149646]  # m
      fz: [5836.974306699793, 13430.811763925767, 18245.38565892727, 22666.745448838945, 27042.71330334272, 31380.98178592013]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0096854117679112, 0.021826364295494192, 0.027793486915524412, 0.032899137091338244, 0.03778340635145973, 0.04241956872587702]  # m
      fz: [6476.853678536941, 20163.75446612931, 27707.508705117616, 34354.30925198599, 40836.50292060575, 47071.51868129195]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0096854117679112, 0.024378307512726814, 0.031145577315854336, 0.037068006431448725, 0.043119158510821515, 0.047639361900751825]  # m
      fz: [3655.3013466458265, 13409.887909713729, 18366.78863688487, 22642.898752929555, 27055.48171520972, 31379.78360640707]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.010023067818649678, 0.018153286657269778, 0.023884325421511844, 0.029339941627490217, 0.03452766929370828, 0.03901103063232122]  # m
        fz: [9310.481280700184, 19196.539418254564, 26425.84948228129, 33540.63923445447, 40690.65985596233, 47071.50914669782]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.010023067818649678, 0.018153286657269778, 0.023884325421511844, 0.029339941627490217, 0.03452766929370828, 0.03901103063232122]  # m
        fz: [9776.005344735193, 20156.366389167295, 27747.141956395357, 35217.6711961772, 42725.192848760445, 49425.08460403271]  # N
    lateral_stiffness: 607893.0505744626  # N/m
    longitudinal_stiffness: 988251.1075147735  # N/m
    torsional_stiffness: 23011.882178180676  # N m/rad
    footprint:
      length: 0.24104987381710433  # m
      width: 0.26880619061053873  # m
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
      sha256: "6ed36416f0160f0dbde4cb5a1105f32b06863f9c9251a4781d852fd4e511e731"
    - path: "templates/truck_bus.yaml"
      sha256: "cd602b75ce2600bcffd870fc578d2017e51709d9b9001c6aaa85aeebadba3409"
  assumed: ["geometry.rolling_circumference", "mass.belt_fraction", "friction.adhesion", "friction.sliding", "static[0].rolling", "static[1].rolling"]
  notes: "Computed by the FTire/calc cycle from the FE tire (FETire) of the design: mesh 144 x 29, 28944 DOF, at 8.5 bar and 8 bar. Computed: mass.total (FE mesh), modal (FETire/modal, named modes, modal strain energy damping), static flat, cleat_transversal, cleat_longitudinal, camber_flat, camber_cleat (FETire/static, load control), lateral/longitudinal/torsional stiffness (secant over the tangential travel at the nominal load, mu = 3), footprint (node extents at the nominal load). From the design: geometry, rim, tread, operating. Assumed (not computed): rolling_circumference = 2 pi (R_free - d_nom / 3); belt profile flat; belt_fraction 0.7; friction tables (mu 1.0 as the FE vertical cases); rolling curves = the static flat curve x 1.00 at 10 km/h and x 1.05 at 100 km/h."
