# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "205/55 R16 91V"
  name: "generic 205/55 R16 91V summer tire built from the passenger_car template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 1.9479599947707897  # m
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
        frequency: 42.38271301859322  # Hz
        damping_ratio: 0.025203354209093674  # -
      out_of_plane_rotation:
        frequency: 46.218504618115155  # Hz
        damping_ratio: 0.030853948228337865  # -
      in_plane_rotation:
        frequency: 49.383716924929914  # Hz
        damping_ratio: 0.03494316341865055  # -
      in_plane_translation:
        frequency: 77.19587932301764  # Hz
        damping_ratio: 0.026290930162373927  # -
      out_of_plane_bending_2:
        frequency: 85.3440057325605  # Hz
        damping_ratio: 0.02382480984875453  # -
      in_plane_bending_2:
        frequency: 99.31225272444138  # Hz
        damping_ratio: 0.017592294062224588  # -
      in_plane_bending_3:
        frequency: 120.48896560366803  # Hz
        damping_ratio: 0.013521919177617133  # -
      out_of_plane_bending_3:
        frequency: 125.08571490998756  # Hz
        damping_ratio: 0.01971535480349442  # -
      in_plane_bending_4:
        frequency: 141.8845249938903  # Hz
        damping_ratio: 0.012884081511267412  # -
      out_of_plane_bending_4:
        frequency: 148.96463012822525  # Hz
        damping_ratio: 0.019323512638456858  # -
      in_plane_bending_5:
        frequency: 161.90537223599293  # Hz
        damping_ratio: 0.014907889726147889  # -
      out_of_plane_bending_5:
        frequency: 165.3607091968828  # Hz
        damping_ratio: 0.02133316458746602  # -
      out_of_plane_bending_6:
        frequency: 179.0756022481037  # Hz
        damping_ratio: 0.025262223497023964  # -
      in_plane_bending_6:
        frequency: 179.40099735962627  # Hz
        damping_ratio: 0.01983669836221566  # -
      out_of_plane_bending_7:
        frequency: 192.31865609304458  # Hz
        damping_ratio: 0.0307524646631366  # -
      in_plane_bending_7:
        frequency: 194.36529967749902  # Hz
        damping_ratio: 0.02740655831317268  # -
  - pressure: 2e+05  # Pa
    modes:
      out_of_plane_translation:
        frequency: 39.67131850092637  # Hz
        damping_ratio: 0.025938473703636458  # -
      out_of_plane_rotation:
        frequency: 43.5507400234084  # Hz
        damping_ratio: 0.03291071765669547  # -
      in_plane_rotation:
        frequency: 47.04832057106809  # Hz
        damping_ratio: 0.03803463925844365  # -
      in_plane_translation:
        frequency: 72.94893353527945  # Hz
        damping_ratio: 0.02866213157771076  # -
      out_of_plane_bending_2:
        frequency: 80.06738671326961  # Hz
        damping_ratio: 0.026351159223548748  # -
      in_plane_bending_2:
        frequency: 92.36155562258604  # Hz
        damping_ratio: 0.01977253053610831  # -
      in_plane_bending_3:
        frequency: 110.99584847213663  # Hz
        damping_ratio: 0.01549001837645484  # -
      out_of_plane_bending_3:
        frequency: 116.4449839529041  # Hz
        damping_ratio: 0.022133216092146208  # -
      in_plane_bending_4:
        frequency: 130.24257999921957  # Hz
        damping_ratio: 0.014867468248215736  # -
      out_of_plane_bending_4:
        frequency: 138.22559333247364  # Hz
        damping_ratio: 0.021865705301978084  # -
      in_plane_bending_5:
        frequency: 148.79188233496478  # Hz
        damping_ratio: 0.016998507445176718  # -
      out_of_plane_bending_5:
        frequency: 153.54337092918968  # Hz
        damping_ratio: 0.024121486980357133  # -
      in_plane_bending_6:
        frequency: 165.85249858307233  # Hz
        damping_ratio: 0.021901035996448003  # -
      out_of_plane_bending_6:
        frequency: 166.95489796614058  # Hz
        damping_ratio: 0.028302560769002158  # -
      out_of_plane_bending_7:
        frequency: 180.55856599830366  # Hz
        damping_ratio: 0.03388370743435968  # -
      in_plane_bending_7:
        frequency: 181.54256624243132  # Hz
        damping_ratio: 0.029321858043187012  # -
static:
  - pressure: 250000.0  # Pa
    flat:
      deflection: [0.003994050614564389, 0.010044247000933083, 0.014396222664911458, 0.01860893977653088, 0.022812506615774032, 0.02677480819970994]  # m
      fz: [844.1207139673742, 2493.069342895826, 3708.342587207896, 4886.434315053378, 6098.37077821753, 7237.4879711588765]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003994050614564389, 0.008133799848453728, 0.011288541203025623, 0.014715869475996917, 0.018444681758398064, 0.02340027013988144]  # m
      fz: [780.4419395599448, 1779.531456842986, 2494.56169807122, 3228.3432035728474, 3951.5178309602816, 4824.916150823341]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003994050614564389, 0.009359323295221525, 0.014003065140833685, 0.01882434280463894, 0.023364070992285855, 0.028190307940703138]  # m
      fz: [625.276941578784, 1566.481346057509, 2358.403898086315, 3213.908697928978, 3914.651683631292, 4824.989515034733]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.003845919742014467, 0.018634780391171227, 0.02275206431466121, 0.026094463571589507, 0.02920986640549464, 0.03208553384510078]  # m
      fz: [357.81931280998793, 3612.7508790155366, 4667.870579057601, 5565.033810667157, 6433.283984311726, 7237.50375496008]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003845919742014467, 0.014830366500159484, 0.0187560716797589, 0.022283018351722757, 0.02587913612988444, 0.029470766487771007]  # m
      fz: [315.7588190155064, 2171.7569917657092, 2889.767357417678, 3526.5195072430247, 4193.28131986056, 4825.008442572117]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.003994050614564389, 0.010044247000933083, 0.014396222664911458, 0.01860893977653088, 0.022812506615774032, 0.02677480819970994]  # m
        fz: [844.1207139673742, 2493.069342895826, 3708.342587207896, 4886.434315053378, 6098.37077821753, 7237.4879711588765]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.003994050614564389, 0.010044247000933083, 0.014396222664911458, 0.01860893977653088, 0.022812506615774032, 0.02677480819970994]  # m
        fz: [886.3267496657429, 2617.7228100406173, 3893.759716568291, 5130.7560308060465, 6403.289317128407, 7599.3623697168205]  # N
    lateral_stiffness: 161504.68638293946  # N/m
    longitudinal_stiffness: 364509.8695129398  # N/m
    torsional_stiffness: 4861.664724721633  # N m/rad
    footprint:
      length: 0.12090462475238796  # m
      width: 0.15964628415419502  # m
  - pressure: 2e+05  # Pa
    flat:
      deflection: [0.0039890165626457865, 0.011022123471467582, 0.0161346303739246, 0.021225256509423984, 0.02612042468134433, 0.030930712793918416]  # m
      fz: [737.3474233795589, 2400.777333967169, 3613.851833912962, 4853.465070338187, 6059.268878228646, 7237.485217775737]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0039890165626457865, 0.008771442477396883, 0.012564106598446322, 0.016792653877620987, 0.021722018916209347, 0.028739589456755893]  # m
      fz: [689.828468718541, 1680.9611216956696, 2404.596395789201, 3131.1236598013397, 3874.0713320139334, 4824.854085456715]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0039890165626457865, 0.01010360012479591, 0.015621473174539935, 0.021196083540389477, 0.02873820208885456, 0.03383419371530375]  # m
      fz: [556.8844818356305, 1482.7937573907366, 2311.950985211551, 2990.0754117057036, 4160.605391035215, 4824.816037548136]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0038460852928974922, 0.020862877869312426, 0.025644213530344646, 0.029479520130255718, 0.03301533036219741, 0.03638880361697223]  # m
      fz: [313.01053894154506, 3573.2661972576275, 4648.949684485772, 5559.186275527919, 6410.910543311231, 7237.506748418901]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0038460852928974922, 0.016541053670470138, 0.021185080045641264, 0.02551263245077967, 0.029784839636837514, 0.034851319133916224]  # m
      fz: [275.6551686877807, 2122.530942670667, 2834.5388207166466, 3503.731432288928, 4133.751867517532, 4824.94988423292]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.0039890165626457865, 0.011022123471467582, 0.0161346303739246, 0.021225256509423984, 0.02612042468134433, 0.030930712793918416]  # m
        fz: [737.3474233795589, 2400.777333967169, 3613.851833912962, 4853.465070338187, 6059.268878228646, 7237.485217775737]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.0039890165626457865, 0.011022123471467582, 0.0161346303739246, 0.021225256509423984, 0.02612042468134433, 0.030930712793918416]  # m
        fz: [774.2147945485369, 2520.8162006655275, 3794.5444256086103, 5096.138323855096, 6362.232322140078, 7599.3594786645235]  # N
    lateral_stiffness: 144198.48048684027  # N/m
    longitudinal_stiffness: 340058.8883508374  # N/m
    torsional_stiffness: 5292.512953471896  # N m/rad
    footprint:
      length: 0.1464112983140508  # m
      width: 0.15970103816193032  # m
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
