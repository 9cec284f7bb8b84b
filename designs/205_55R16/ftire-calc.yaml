# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "205/55 R16 91V"
  name: "generic 205/55 R16 91V summer tire built from the passenger_car template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 1.9476725147027372  # m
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
        frequency: 39.292899658976914  # Hz
        damping_ratio: 0.01999101165904937  # -
      out_of_plane_rotation:
        frequency: 44.30965674779014  # Hz
        damping_ratio: 0.026984712260800764  # -
      in_plane_rotation:
        frequency: 49.34558872623105  # Hz
        damping_ratio: 0.03496592386953654  # -
      in_plane_translation:
        frequency: 76.33598994320914  # Hz
        damping_ratio: 0.025148238410524052  # -
      out_of_plane_bending_2:
        frequency: 84.87331898509869  # Hz
        damping_ratio: 0.023042549730788314  # -
      in_plane_bending_2:
        frequency: 98.92264633038023  # Hz
        damping_ratio: 0.017125334938707035  # -
      in_plane_bending_3:
        frequency: 120.1550514168673  # Hz
        damping_ratio: 0.013024010078112847  # -
      out_of_plane_bending_3:
        frequency: 124.50966597108363  # Hz
        damping_ratio: 0.018775964007276415  # -
      in_plane_bending_4:
        frequency: 141.1722476107346  # Hz
        damping_ratio: 0.012102937394404075  # -
      out_of_plane_bending_4:
        frequency: 147.5890663045365  # Hz
        damping_ratio: 0.01782879787561022  # -
      in_plane_bending_5:
        frequency: 160.2524661725176  # Hz
        damping_ratio: 0.014037589657499955  # -
      out_of_plane_bending_5:
        frequency: 162.74459795788212  # Hz
        damping_ratio: 0.019698469193955327  # -
      out_of_plane_bending_6:
        frequency: 174.91590683395225  # Hz
        damping_ratio: 0.024340845123985405  # -
      in_plane_bending_6:
        frequency: 176.13197555239952  # Hz
        damping_ratio: 0.01959871089488856  # -
      out_of_plane_bending_7:
        frequency: 186.63061729074806  # Hz
        damping_ratio: 0.03158467448086676  # -
      in_plane_bending_7:
        frequency: 189.15408833058376  # Hz
        damping_ratio: 0.028794794004549953  # -
  - pressure: 2e+05  # Pa
    modes:
      out_of_plane_translation:
        frequency: 36.56482172511142  # Hz
        damping_ratio: 0.020212444553488765  # -
      out_of_plane_rotation:
        frequency: 41.541716606413715  # Hz
        damping_ratio: 0.028729721803759427  # -
      in_plane_rotation:
        frequency: 47.01859696879721  # Hz
        damping_ratio: 0.038054624310013774  # -
      in_plane_translation:
        frequency: 72.01965846936794  # Hz
        damping_ratio: 0.027326862032138806  # -
      out_of_plane_bending_2:
        frequency: 79.53806997602028  # Hz
        damping_ratio: 0.025366194949289992  # -
      in_plane_bending_2:
        frequency: 91.9397708957533  # Hz
        damping_ratio: 0.01913351956189475  # -
      in_plane_bending_3:
        frequency: 110.61816929680938  # Hz
        damping_ratio: 0.014810180053799034  # -
      out_of_plane_bending_3:
        frequency: 115.779926372148  # Hz
        damping_ratio: 0.020902311167555265  # -
      in_plane_bending_4:
        frequency: 129.4640609974464  # Hz
        damping_ratio: 0.013873627454177966  # -
      out_of_plane_bending_4:
        frequency: 136.71094068095408  # Hz
        damping_ratio: 0.02001453189540094  # -
      in_plane_bending_5:
        frequency: 147.11111981637518  # Hz
        damping_ratio: 0.0159244427278152  # -
      out_of_plane_bending_5:
        frequency: 150.80561669758444  # Hz
        damping_ratio: 0.02215050160451977  # -
      in_plane_bending_6:
        frequency: 162.74849330204952  # Hz
        damping_ratio: 0.021489739767850666  # -
      out_of_plane_bending_6:
        frequency: 162.8201074429738  # Hz
        damping_ratio: 0.02710282389201205  # -
      out_of_plane_bending_7:
        frequency: 175.1798346477889  # Hz
        damping_ratio: 0.034355443818676584  # -
      in_plane_bending_7:
        frequency: 176.8275617618837  # Hz
        damping_ratio: 0.030463677807829857  # -
static:
  - pressure: 250000.0  # Pa
    flat:
      deflection: [0.003994153729801629, 0.010082899261098436, 0.014471721945711117, 0.018731018736418154, 0.02299402302469407, 0.027043756411682125]  # m
      fz: [839.4153895585259, 2487.0320924024845, 3701.531411316091, 4879.504031382751, 6090.375377195189, 7237.48777017737]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003994153729801629, 0.008159109110066402, 0.011328190922840008, 0.014786464320694893, 0.018537634679659423, 0.023545850059501904]  # m
      fz: [776.4956529643566, 1777.7163041049025, 2490.7376575157123, 3227.2399444635694, 3950.1848869364726, 4824.907494824588]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003994153729801629, 0.009386838756109525, 0.014054086791021315, 0.018902164144888548, 0.02346975595183405, 0.028322788325436523]  # m
      fz: [622.5225762199025, 1564.37866215731, 2356.515887149128, 3212.3535886328573, 3915.6864916525215, 4824.988149352042]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0038463549944168806, 0.018756903437314395, 0.02291416060980924, 0.026293249716637893, 0.029443294170010306, 0.03237508066495867]  # m
      fz: [355.0805463730567, 3608.790900043997, 4664.1234464394365, 5562.512614167366, 6428.390800802732, 7237.503267339724]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0038463549944168806, 0.014929749188298844, 0.018860984082408362, 0.02239989983928288, 0.02601247702843345, 0.029634755221944233]  # m
      fz: [313.1559450340221, 2178.4918003296575, 2893.64564532902, 3528.6192447222215, 4194.303328516193, 4825.0058981593875]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.003994153729801629, 0.010082899261098436, 0.014471721945711117, 0.018731018736418154, 0.02299402302469407, 0.027043756411682125]  # m
        fz: [839.4153895585259, 2487.0320924024845, 3701.531411316091, 4879.504031382751, 6090.375377195189, 7237.48777017737]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.003994153729801629, 0.010082899261098436, 0.014471721945711117, 0.018731018736418154, 0.02299402302469407, 0.027043756411682125]  # m
        fz: [881.3861590364522, 2611.383697022609, 3886.6079818818957, 5123.479232951889, 6394.894146054949, 7599.362158686239]  # N
    lateral_stiffness: 142820.67691441198  # N/m
    longitudinal_stiffness: 362158.8192176677  # N/m
    torsional_stiffness: 4810.101226172385  # N m/rad
    footprint:
      length: 0.12090512523666487  # m
      width: 0.15978073107628157  # m
  - pressure: 2e+05  # Pa
    flat:
      deflection: [0.003989103008667051, 0.011073482261037972, 0.016239951558475435, 0.021406753691796652, 0.026402773054518436, 0.03133690260084379]  # m
      fz: [732.5653639749908, 2393.2139446323126, 3604.2269462834947, 4842.606789424786, 6051.355278711123, 7237.481736495908]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003989103008667051, 0.00880636378999982, 0.012619658010522748, 0.016887017863250725, 0.021847525561146924, 0.028987884286519754]  # m
      fz: [685.5616402948108, 1679.100216849693, 2401.09670162363, 3130.120810530316, 3871.022717800545, 4824.822788264123]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003989103008667051, 0.010139841993932952, 0.01569048900160099, 0.02129852255962875, 0.028858932778453847, 0.03398325896352832]  # m
      fz: [553.9974659735312, 1480.5138418979225, 2310.2019505507487, 2990.5614077554114, 4157.4953681076, 4824.844139308589]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.003846443738086016, 0.021021218998453557, 0.02585699502708505, 0.02975007492232101, 0.033360738429663424, 0.036806934583547]  # m
      fz: [310.28240360723095, 3568.231863824378, 4642.633438879083, 5551.545891139832, 6407.051997036785, 7237.503272447237]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003846443738086016, 0.01662582820227799, 0.0212965441044246, 0.02565234468971152, 0.029961928235405652, 0.03513219213080817]  # m
      fz: [273.9617488166843, 2122.509487318431, 2834.116302446532, 3502.471907727218, 4130.307963726234, 4824.940661808376]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.003989103008667051, 0.011073482261037972, 0.016239951558475435, 0.021406753691796652, 0.026402773054518436, 0.03133690260084379]  # m
        fz: [732.5653639749908, 2393.2139446323126, 3604.2269462834947, 4842.606789424786, 6051.355278711123, 7237.481736495908]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.003989103008667051, 0.011073482261037972, 0.016239951558475435, 0.021406753691796652, 0.026402773054518436, 0.03133690260084379]  # m
        fz: [769.1936321737403, 2512.8746418639284, 3784.4382935976696, 5084.737128896026, 6353.923042646679, 7599.355823320704]  # N
    lateral_stiffness: 125656.21008049106  # N/m
    longitudinal_stiffness: 338214.7756012164  # N/m
    torsional_stiffness: 5210.12559531077  # N m/rad
    footprint:
      length: 0.14640737281811983  # m
      width: 0.15947848270481058  # m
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
