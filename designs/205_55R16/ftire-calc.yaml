# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "205/55 R16 91V"
  name: "generic 205/55 R16 91V summer tire built from the passenger_car template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 1.9472691512141882  # m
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
  total: 9.005751887507337  # kg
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
        frequency: 37.897866011866476  # Hz
        damping_ratio: 0.0180125045614382  # -
      out_of_plane_rotation:
        frequency: 41.60306398042951  # Hz
        damping_ratio: 0.023452927959449178  # -
      in_plane_rotation:
        frequency: 49.02318651257118  # Hz
        damping_ratio: 0.03541929339443025  # -
      in_plane_translation:
        frequency: 75.44652433648503  # Hz
        damping_ratio: 0.02361345798967396  # -
      out_of_plane_bending_2:
        frequency: 83.3810953105311  # Hz
        damping_ratio: 0.020511809834076574  # -
      in_plane_bending_2:
        frequency: 98.6882313704817  # Hz
        damping_ratio: 0.015750042967986724  # -
      in_plane_bending_3:
        frequency: 120.52978878499019  # Hz
        damping_ratio: 0.012307662130223775  # -
      out_of_plane_bending_3:
        frequency: 124.59321628281178  # Hz
        damping_ratio: 0.01757774322968115  # -
      in_plane_bending_4:
        frequency: 141.7384623893076  # Hz
        damping_ratio: 0.011653835891733251  # -
      out_of_plane_bending_4:
        frequency: 148.27916279247157  # Hz
        damping_ratio: 0.01711102482319127  # -
      in_plane_bending_5:
        frequency: 160.25481882412936  # Hz
        damping_ratio: 0.01356953681639707  # -
      out_of_plane_bending_5:
        frequency: 162.70166515785218  # Hz
        damping_ratio: 0.019022963656940235  # -
      out_of_plane_bending_6:
        frequency: 172.175524191933  # Hz
        damping_ratio: 0.023842984576927125  # -
      in_plane_bending_6:
        frequency: 173.80457768331704  # Hz
        damping_ratio: 0.0193756027132818  # -
      out_of_plane_bending_7:
        frequency: 178.39954979576527  # Hz
        damping_ratio: 0.03279442443086637  # -
      in_plane_bending_7:
        frequency: 181.3260723892516  # Hz
        damping_ratio: 0.03044550035258769  # -
  - pressure: 2e+05  # Pa
    modes:
      out_of_plane_translation:
        frequency: 35.21724087595921  # Hz
        damping_ratio: 0.01820952176883035  # -
      out_of_plane_rotation:
        frequency: 38.82189050805806  # Hz
        damping_ratio: 0.02526425652785584  # -
      in_plane_rotation:
        frequency: 46.75203963087888  # Hz
        damping_ratio: 0.03847877904527909  # -
      in_plane_translation:
        frequency: 71.05976156002912  # Hz
        damping_ratio: 0.02571781748819789  # -
      out_of_plane_bending_2:
        frequency: 77.91647000792655  # Hz
        damping_ratio: 0.022639086453260144  # -
      in_plane_bending_2:
        frequency: 91.60343016194642  # Hz
        damping_ratio: 0.017581253992554068  # -
      in_plane_bending_3:
        frequency: 110.92161338797702  # Hz
        damping_ratio: 0.013973639096037108  # -
      out_of_plane_bending_3:
        frequency: 115.75201071836011  # Hz
        damping_ratio: 0.01955438081624969  # -
      in_plane_bending_4:
        frequency: 129.969837238909  # Hz
        damping_ratio: 0.013358624578425071  # -
      out_of_plane_bending_4:
        frequency: 137.30463686349103  # Hz
        damping_ratio: 0.019210554200436533  # -
      in_plane_bending_5:
        frequency: 147.05962342079576  # Hz
        damping_ratio: 0.015415298431338337  # -
      out_of_plane_bending_5:
        frequency: 150.67452539727716  # Hz
        damping_ratio: 0.02141568077893914  # -
      out_of_plane_bending_6:
        frequency: 160.09956305197227  # Hz
        damping_ratio: 0.02656871709931393  # -
      in_plane_bending_6:
        frequency: 160.5167632039592  # Hz
        damping_ratio: 0.02124620950319689  # -
      out_of_plane_bending_7:
        frequency: 167.44249618586105  # Hz
        damping_ratio: 0.03547936083955974  # -
      in_plane_bending_7:
        frequency: 169.6737671038974  # Hz
        damping_ratio: 0.03209245186043842  # -
static:
  - pressure: 250000.0  # Pa
    flat:
      deflection: [0.003994134747880164, 0.010110882829500938, 0.014554825591077517, 0.018879557208611567, 0.02323438403683991, 0.02740113448168878]  # m
      fz: [836.0129159868274, 2474.864124225033, 3689.9699923143075, 4867.019378678797, 6081.934850071804, 7237.481106539159]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003994134747880164, 0.00817627485994393, 0.011384328265509214, 0.01490465007982887, 0.018723303992297456, 0.023881931034694208]  # m
      fz: [773.8135956344711, 1769.5980625439752, 2481.4783133199503, 3220.8782380964885, 3944.277145251467, 4824.884602969593]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003994134747880164, 0.009405532234921441, 0.014088023670745603, 0.018956349095477717, 0.023533417904181557, 0.028382708503988767]  # m
      fz: [620.6442409678524, 1563.0699015230462, 2354.9810004818823, 3212.523377936455, 3915.754835808248, 4824.992606220255]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0038457338480153654, 0.01896915860120292, 0.023126591483533524, 0.026522615412613266, 0.029691496702006673, 0.03270283126626058]  # m
      fz: [350.2705485402005, 3630.5270194366467, 4675.854348135064, 5569.587729746197, 6424.338085148941, 7237.488041595641]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0038457338480153654, 0.01505048528179966, 0.018990127743830805, 0.02255324008619417, 0.02620350636386406, 0.029922296121925134]  # m
      fz: [309.9352525216026, 2186.194400050329, 2896.8352617958926, 3529.2443327383194, 4191.522751723597, 4825.081790097186]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.003994134747880164, 0.010110882829500938, 0.014554825591077517, 0.018879557208611567, 0.02323438403683991, 0.02740113448168878]  # m
        fz: [836.0129159868274, 2474.864124225033, 3689.9699923143075, 4867.019378678797, 6081.934850071804, 7237.481106539159]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.003994134747880164, 0.010110882829500938, 0.014554825591077517, 0.018879557208611567, 0.02323438403683991, 0.02740113448168878]  # m
        fz: [877.8135617861687, 2598.6073304362844, 3874.468491930023, 5110.370347612737, 6386.031592575395, 7599.355161866117]  # N
    lateral_stiffness: 128904.14988488695  # N/m
    longitudinal_stiffness: 359174.8854702798  # N/m
    torsional_stiffness: 4739.486720221281  # N m/rad
    footprint:
      length: 0.1208746478467107  # m
      width: 0.15990438490337316  # m
  - pressure: 2e+05  # Pa
    flat:
      deflection: [0.003989088448789829, 0.011113715471377465, 0.016360763158220864, 0.02163434485394241, 0.026741044074067234, 0.03184817609420715]  # m
      fz: [728.8413790537778, 2378.3297181821317, 3588.532346463447, 4831.068260955573, 6038.850548507201, 7237.554742533369]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003989088448789829, 0.008843335491459738, 0.012702059824951036, 0.017051468170870897, 0.022115279432657994, 0.029531649766459046]  # m
      fz: [681.0732953917573, 1672.5219034489073, 2392.0215408373656, 3122.97368918317, 3863.052181966355, 4824.766012427787]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003989088448789829, 0.010166851190081323, 0.015742732338560102, 0.021372041108169943, 0.02894280994183477, 0.034085732262038315]  # m
      fz: [551.8494684610843, 1478.7215522604367, 2309.3221060522023, 2991.1203983321293, 4166.631848306098, 4824.761153927011]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0038459180394649537, 0.021284737070364542, 0.02613616974543396, 0.03005989097700729, 0.033747751850597245, 0.03728449093665758]  # m
      fz: [305.7428358597097, 3586.5987462603784, 4652.142373851252, 5549.905443057799, 6405.579218121348, 7237.702304321978]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0038459180394649537, 0.01679265693192257, 0.021484892200774937, 0.02587146787476712, 0.030255768043696278, 0.0356260634749128]  # m
      fz: [270.5841264405519, 2129.7538867098883, 2838.1762251053783, 3500.6799294732305, 4124.852820669777, 4824.918720119754]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.003989088448789829, 0.011113715471377465, 0.016360763158220864, 0.02163434485394241, 0.026741044074067234, 0.03184817609420715]  # m
        fz: [728.8413790537778, 2378.3297181821317, 3588.532346463447, 4831.068260955573, 6038.850548507201, 7237.554742533369]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.003989088448789829, 0.011113715471377465, 0.016360763158220864, 0.02163434485394241, 0.026741044074067234, 0.03184817609420715]  # m
        fz: [765.2834480064668, 2497.2462040912383, 3767.9589637866197, 5072.621674003352, 6340.793075932561, 7599.432479660038]  # N
    lateral_stiffness: 113005.46874500133  # N/m
    longitudinal_stiffness: 334984.0829119958  # N/m
    torsional_stiffness: 5039.405737652631  # N m/rad
    footprint:
      length: 0.14636230180780713  # m
      width: 0.1595693392048049  # m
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
