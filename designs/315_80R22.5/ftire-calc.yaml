# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "315/80 R22.5 156/150L"
  name: "generic 315/80 R22.5 156/150L steer-axle tire built from the truck_bus template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 3.331378574008997  # m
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
        frequency: 33.96891774893587  # Hz
        damping_ratio: 0.01425593038559106  # -
      out_of_plane_translation:
        frequency: 37.55038947216479  # Hz
        damping_ratio: 0.021190196341642833  # -
      out_of_plane_rotation:
        frequency: 40.26428717496305  # Hz
        damping_ratio: 0.02502224560434241  # -
      in_plane_translation:
        frequency: 72.69578179057943  # Hz
        damping_ratio: 0.020632599570642146  # -
      out_of_plane_bending_2:
        frequency: 74.49691053303951  # Hz
        damping_ratio: 0.02469993311540852  # -
      in_plane_bending_2:
        frequency: 94.86930508962871  # Hz
        damping_ratio: 0.016698461223468398  # -
      in_plane_bending_3:
        frequency: 109.72005560680662  # Hz
        damping_ratio: 0.014109186372350872  # -
      out_of_plane_bending_3:
        frequency: 111.4910816866896  # Hz
        damping_ratio: 0.021960057614498207  # -
      in_plane_bending_4:
        frequency: 123.74186242508424  # Hz
        damping_ratio: 0.01464963848763989  # -
      out_of_plane_bending_4:
        frequency: 132.21945822209332  # Hz
        damping_ratio: 0.022575492124309544  # -
      in_plane_bending_5:
        frequency: 137.82139006587536  # Hz
        damping_ratio: 0.018589930461789996  # -
      out_of_plane_bending_5:
        frequency: 145.64418672233413  # Hz
        damping_ratio: 0.02677964038670786  # -
      in_plane_bending_6:
        frequency: 152.50396822196825  # Hz
        damping_ratio: 0.02498396594837347  # -
      out_of_plane_bending_6:
        frequency: 158.34087870526037  # Hz
        damping_ratio: 0.03292836135985711  # -
      in_plane_bending_7:
        frequency: 168.03655185378238  # Hz
        damping_ratio: 0.031702158140948046  # -
      out_of_plane_bending_7:
        frequency: 172.29178164731164  # Hz
        damping_ratio: 0.03865892387222903  # -
  - pressure: 8e+05  # Pa
    modes:
      in_plane_rotation:
        frequency: 33.2078651780398  # Hz
        damping_ratio: 0.014834199949414591  # -
      out_of_plane_translation:
        frequency: 36.81823125808103  # Hz
        damping_ratio: 0.021313382873241006  # -
      out_of_plane_rotation:
        frequency: 39.53147111605463  # Hz
        damping_ratio: 0.025479418314361825  # -
      in_plane_translation:
        frequency: 71.41793303373224  # Hz
        damping_ratio: 0.02113049900510386  # -
      out_of_plane_bending_2:
        frequency: 73.30526106869496  # Hz
        damping_ratio: 0.025195587569013207  # -
      in_plane_bending_2:
        frequency: 93.02027011508068  # Hz
        damping_ratio: 0.017161149465486875  # -
      in_plane_bending_3:
        frequency: 107.37790713750002  # Hz
        damping_ratio: 0.014545429258472891  # -
      out_of_plane_bending_3:
        frequency: 109.52641543731768  # Hz
        damping_ratio: 0.0224180075865991  # -
      in_plane_bending_4:
        frequency: 121.02135397365856  # Hz
        damping_ratio: 0.015105950823833677  # -
      out_of_plane_bending_4:
        frequency: 129.79356079512414  # Hz
        damping_ratio: 0.023110388785362097  # -
      in_plane_bending_5:
        frequency: 134.9049767567361  # Hz
        damping_ratio: 0.01909632731701005  # -
      out_of_plane_bending_5:
        frequency: 143.0858639674962  # Hz
        damping_ratio: 0.02742137212374191  # -
      in_plane_bending_6:
        frequency: 149.57779429311933  # Hz
        damping_ratio: 0.025485948706930422  # -
      out_of_plane_bending_6:
        frequency: 155.83978301217772  # Hz
        damping_ratio: 0.03360289820540671  # -
      in_plane_bending_7:
        frequency: 165.21045900722544  # Hz
        damping_ratio: 0.03208751342894941  # -
      out_of_plane_bending_7:
        frequency: 169.90693839934997  # Hz
        damping_ratio: 0.03923014629843412  # -
static:
  - pressure: 850000.0  # Pa
    flat:
      deflection: [0.010027002824030093, 0.017810937164981392, 0.02321613074538376, 0.028350560636121094, 0.03331602514114591, 0.037639498287437644]  # m
      fz: [9642.862727144973, 19550.86958232372, 26699.604694651553, 33642.55699174477, 40699.63217730854, 47071.514018153575]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010027002824030093, 0.019230691683090342, 0.025183296228756473, 0.030736293295813063, 0.03633202716041624, 0.04267350059818657]  # m
      fz: [5614.325369747223, 12797.571487225687, 17689.74284380415, 22230.199153261176, 26643.168321969315, 31380.84797648222]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010027002824030093, 0.018557603665229974, 0.023544842515597707, 0.028052070006385, 0.03245568635504583, 0.036830591081530015]  # m
      fz: [5972.994184331112, 13583.560653046217, 18379.090300643278, 22780.512814340986, 27103.244907439635, 31383.7361346908]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.009687301139398079, 0.021309714727855533, 0.027028103653961886, 0.03186649648719863, 0.03646632875740669, 0.04080263988202336]  # m
      fz: [6725.6642909728025, 20319.020233547097, 27879.77710962697, 34494.445508441466, 40923.020376070606, 47072.74535948618]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.009687301139398079, 0.02408948539897126, 0.03050624908086627, 0.036029234081901305, 0.04160041430010593, 0.046255225319927026]  # m
      fz: [3720.9768828066044, 13662.886428071353, 18609.129320804394, 22841.79587194994, 27008.995055806634, 31379.221213213877]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.010027002824030093, 0.017810937164981392, 0.02321613074538376, 0.028350560636121094, 0.03331602514114591, 0.037639498287437644]  # m
        fz: [9642.862727144973, 19550.86958232372, 26699.604694651553, 33642.55699174477, 40699.63217730854, 47071.514018153575]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.010027002824030093, 0.017810937164981392, 0.02321613074538376, 0.028350560636121094, 0.03331602514114591, 0.037639498287437644]  # m
        fz: [10125.005863502221, 20528.413061439907, 28034.58492938413, 35324.68484133201, 42734.61378617396, 49425.08971906126]  # N
    lateral_stiffness: 627446.5624200258  # N/m
    longitudinal_stiffness: 1002390.5515338173  # N/m
    torsional_stiffness: 21068.702936282505  # N m/rad
    footprint:
      length: 0.21707891070954793  # m
      width: 0.24109107148725312  # m
  - pressure: 8e+05  # Pa
    flat:
      deflection: [0.010022975846658613, 0.01810551121978088, 0.023788532462136924, 0.029192568274798717, 0.03441732531450735, 0.03891082154016355]  # m
      fz: [9354.424542843532, 19247.442635046864, 26469.35538843179, 33492.055544324205, 40691.106136934766, 47071.48163520826]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010022975846658613, 0.019421987027273546, 0.02558503548804929, 0.03139101607793825, 0.037302788443334886, 0.044250001690202]  # m
      fz: [5516.342732147453, 12655.655501665882, 17549.648691102335, 22104.766073485003, 26518.902106602414, 31380.81983298406]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.010022975846658613, 0.01876971663225478, 0.023938149287697677, 0.028640680135373155, 0.03327560100992666, 0.03791580908712314]  # m
      fz: [5851.012494867268, 13441.107836133042, 18251.286466850797, 22670.212635839038, 27038.74502778835, 31380.98069585232]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.009685318388384335, 0.021737721914035717, 0.027709707375456666, 0.032780069242076854, 0.037603932115774036, 0.042169326034405236]  # m
      fz: [6517.795965958861, 20117.26476427281, 27716.271560114852, 34384.122355341075, 40857.07627163678, 47071.522792624164]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.009685318388384335, 0.024382486040216964, 0.031036108395253302, 0.03683038287483636, 0.042741210219844394, 0.047423960448098705]  # m
      fz: [3654.3314845778473, 13518.460025535393, 18463.059418951372, 22712.060009094166, 26980.11923083141, 31379.346354308975]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.010022975846658613, 0.01810551121978088, 0.023788532462136924, 0.029192568274798717, 0.03441732531450735, 0.03891082154016355]  # m
        fz: [9354.424542843532, 19247.442635046864, 26469.35538843179, 33492.055544324205, 40691.106136934766, 47071.48163520826]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.010022975846658613, 0.01810551121978088, 0.023788532462136924, 0.029192568274798717, 0.03441732531450735, 0.03891082154016355]  # m
        fz: [9822.14576998571, 20209.81476679921, 27792.82315785338, 35166.65832154042, 42725.66144378151, 49425.05571696868]  # N
    lateral_stiffness: 613887.7331552437  # N/m
    longitudinal_stiffness: 982668.9724421067  # N/m
    torsional_stiffness: 22454.395926050503  # N m/rad
    footprint:
      length: 0.24110532858949985  # m
      width: 0.24127382005839007  # m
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
