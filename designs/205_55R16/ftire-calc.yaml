# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "205/55 R16 91V"
  name: "generic 205/55 R16 91V summer tire built from the passenger_car template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 1.9479593324236808  # m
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
        frequency: 42.38271301883028  # Hz
        damping_ratio: 0.025203354208694392  # -
      out_of_plane_rotation:
        frequency: 46.21850461834895  # Hz
        damping_ratio: 0.030853948227781244  # -
      in_plane_rotation:
        frequency: 49.38371692471132  # Hz
        damping_ratio: 0.03494316341898075  # -
      in_plane_translation:
        frequency: 77.1958793228757  # Hz
        damping_ratio: 0.02629093016240023  # -
      out_of_plane_bending_2:
        frequency: 85.34400573261833  # Hz
        damping_ratio: 0.02382480984864867  # -
      in_plane_bending_2:
        frequency: 99.31225272424585  # Hz
        damping_ratio: 0.017592294062285494  # -
      in_plane_bending_3:
        frequency: 120.48896560328791  # Hz
        damping_ratio: 0.01352191917768706  # -
      out_of_plane_bending_3:
        frequency: 125.08571490986945  # Hz
        damping_ratio: 0.019715354803509957  # -
      in_plane_bending_4:
        frequency: 141.88452499331382  # Hz
        damping_ratio: 0.012884081511333495  # -
      out_of_plane_bending_4:
        frequency: 148.96463012793254  # Hz
        damping_ratio: 0.01932351263850791  # -
      in_plane_bending_5:
        frequency: 161.90537223526374  # Hz
        damping_ratio: 0.014907889726166617  # -
      out_of_plane_bending_5:
        frequency: 165.36070919641693  # Hz
        damping_ratio: 0.02133316458751292  # -
      out_of_plane_bending_6:
        frequency: 179.0756022475106  # Hz
        damping_ratio: 0.02526222349703191  # -
      in_plane_bending_6:
        frequency: 179.40099735883496  # Hz
        damping_ratio: 0.019836698362156936  # -
      out_of_plane_bending_7:
        frequency: 192.31865609236402  # Hz
        damping_ratio: 0.030752464663115108  # -
      in_plane_bending_7:
        frequency: 194.365299676726  # Hz
        damping_ratio: 0.027406558312975546  # -
  - pressure: 2e+05  # Pa
    modes:
      out_of_plane_translation:
        frequency: 39.67131850095728  # Hz
        damping_ratio: 0.025938473703493274  # -
      out_of_plane_rotation:
        frequency: 43.55074002346126  # Hz
        damping_ratio: 0.032910717656499035  # -
      in_plane_rotation:
        frequency: 47.04832057109216  # Hz
        damping_ratio: 0.03803463925830226  # -
      in_plane_translation:
        frequency: 72.9489335353565  # Hz
        damping_ratio: 0.028662131577612555  # -
      out_of_plane_bending_2:
        frequency: 80.06738671337402  # Hz
        damping_ratio: 0.02635115922344192  # -
      in_plane_bending_2:
        frequency: 92.3615556227023  # Hz
        damping_ratio: 0.019772530536043924  # -
      in_plane_bending_3:
        frequency: 110.9958484722214  # Hz
        damping_ratio: 0.01549001837641982  # -
      out_of_plane_bending_3:
        frequency: 116.44498395306287  # Hz
        damping_ratio: 0.02213321609207127  # -
      in_plane_bending_4:
        frequency: 130.24257999927707  # Hz
        damping_ratio: 0.014867468248175635  # -
      out_of_plane_bending_4:
        frequency: 138.22559333264496  # Hz
        damping_ratio: 0.0218657053019007  # -
      in_plane_bending_5:
        frequency: 148.79188233502575  # Hz
        damping_ratio: 0.016998507445117883  # -
      out_of_plane_bending_5:
        frequency: 153.54337092937385  # Hz
        damping_ratio: 0.024121486980260533  # -
      in_plane_bending_6:
        frequency: 165.85249858315115  # Hz
        damping_ratio: 0.02190103599632993  # -
      out_of_plane_bending_6:
        frequency: 166.95489796632518  # Hz
        damping_ratio: 0.028302560768877345  # -
      out_of_plane_bending_7:
        frequency: 180.55856599850748  # Hz
        damping_ratio: 0.03388370743419729  # -
      in_plane_bending_7:
        frequency: 181.54256624256246  # Hz
        damping_ratio: 0.029321858043009533  # -
static:
  - pressure: 250000.0  # Pa
    flat:
      deflection: [0.003994050614563992, 0.01004470961927846, 0.014396964235493227, 0.018609527313397437, 0.022812772463313473, 0.0267745497124541]  # m
      fz: [844.063701413326, 2493.0421650466983, 3708.413369095737, 4886.5128346468955, 6098.3149435874775, 7237.435394212233]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003994050614563992, 0.008145999042230203, 0.011297465027078082, 0.014723434746079803, 0.018451261069708066, 0.02340495226540901]  # m
      fz: [778.518847905334, 1781.0829469071316, 2495.3977197236513, 3228.849644529651, 3951.8691532592543, 4824.988994254229]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003994050614563992, 0.009359555517809433, 0.01400398743733015, 0.018825020318455867, 0.023364367596500558, 0.028159463365868918]  # m
      fz: [625.2533860937872, 1566.3861664216518, 2358.4513708835175, 3213.958221473145, 3914.664400274876, 4824.845108704451]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.00384591974201264, 0.018635744900774232, 0.022839690792371588, 0.02612314281138806, 0.02919348830765238, 0.03208374130874413]  # m
      fz: [357.797131438145, 3577.1498563008818, 4672.039805630122, 5565.868076762131, 6426.297961897776, 7237.486020919654]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.00384591974201264, 0.014829396065485242, 0.018756045222800555, 0.02228272536276626, 0.025878947140201267, 0.029470079914933993]  # m
      fz: [315.78489169159485, 2171.4132920807106, 2889.6821951998613, 3526.4177214443207, 4193.227923591747, 4825.142499055664]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.003994050614563992, 0.01004470961927846, 0.014396964235493227, 0.018609527313397437, 0.022812772463313473, 0.0267745497124541]  # m
        fz: [844.063701413326, 2493.0421650466983, 3708.413369095737, 4886.5128346468955, 6098.3149435874775, 7237.435394212233]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.003994050614563992, 0.01004470961927846, 0.014396964235493227, 0.018609527313397437, 0.022812772463313473, 0.0267745497124541]  # m
        fz: [886.2668864839924, 2617.6942732990333, 3893.834037550524, 5130.83847637924, 6403.230690766852, 7599.307163922846]  # N
    lateral_stiffness: 161521.1545225219  # N/m
    longitudinal_stiffness: 364550.9157442599  # N/m
    torsional_stiffness: 4862.186930875415  # N m/rad
    footprint:
      length: 0.1209045359848489  # m
      width: 0.1596462319199502  # m
  - pressure: 2e+05  # Pa
    flat:
      deflection: [0.0039890165626449816, 0.011022868379281864, 0.016135809434664874, 0.02125803398932175, 0.026130996243984315, 0.030931724229609152]  # m
      fz: [737.2772905851368, 2400.751132672906, 3608.2939598806674, 4858.591371657463, 6059.821412088254, 7237.445570244863]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0039890165626449816, 0.008771425106333594, 0.012564327419698665, 0.01679297937812222, 0.021722583919947795, 0.028741125090888935]  # m
      fz: [689.8306161375057, 1680.9126925406474, 2404.5803086688256, 3131.100284794825, 3874.073949808193, 4824.984069958172]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0039890165626449816, 0.010104000507267823, 0.015622938574425604, 0.021197325233334154, 0.028742867861436656, 0.033831187924951274]  # m
      fz: [556.8522275830043, 1482.6760480101145, 2312.0078338432804, 2989.872344390498, 4160.359376862621, 4824.974172214022]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0038460852928959475, 0.020862544923921016, 0.02574296306639023, 0.029443863375818648, 0.03296699650144014, 0.03638853458360637]  # m
      fz: [313.01639845510755, 3537.8718733738606, 4667.547010601209, 5552.537464595652, 6400.041204291546, 7237.1289682658935]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0038460852928959475, 0.01653918116299064, 0.02118377842017918, 0.0255118529142618, 0.0297846927493428, 0.034850691858109795]  # m
      fz: [275.6935102689068, 2122.257036221791, 2834.338277615776, 3503.586122267567, 4133.689064937863, 4824.990753124969]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.0039890165626449816, 0.011022868379281864, 0.016135809434664874, 0.02125803398932175, 0.026130996243984315, 0.030931724229609152]  # m
        fz: [737.2772905851368, 2400.751132672906, 3608.2939598806674, 4858.591371657463, 6059.821412088254, 7237.445570244863]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.0039890165626449816, 0.011022868379281864, 0.016135809434664874, 0.02125803398932175, 0.026130996243984315, 0.030931724229609152]  # m
        fz: [774.1411551143937, 2520.788689306551, 3788.708657874701, 5101.520940240337, 6362.812482692667, 7599.317848757107]  # N
    lateral_stiffness: 144240.50476918407  # N/m
    longitudinal_stiffness: 339889.8541173655  # N/m
    torsional_stiffness: 5291.650170278009  # N m/rad
    footprint:
      length: 0.14641118579965498  # m
      width: 0.15969889775680784  # m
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
  date: "2026-12-17"
  inputs:
    - path: "designs/205_55R16/design.yaml"
      sha256: "5f4446f3edeb4d02db07278cef167208c1c6fbc5d74587e7e1d046ef8ad70c26"
    - path: "templates/passenger_car.yaml"
      sha256: "b43e66f364c4193d354e80be4ff9d1d4cd7876c3a1bb131e872802abe7ef0039"
  assumed: ["geometry.rolling_circumference", "mass.belt_fraction", "friction.adhesion", "friction.sliding", "static[0].rolling", "static[1].rolling"]
  notes: "Computed by the FTire/calc cycle from the FE tire (FETire) of the design: mesh 72 x 25, 11880 DOF, at 2.5 bar and 2 bar. Computed: mass.total (FE mesh), modal (FETire/modal, named modes, modal strain energy damping), static flat, cleat_transversal, cleat_longitudinal, camber_flat, camber_cleat (FETire/static, load control), lateral/longitudinal/torsional stiffness (secant over the tangential travel at the nominal load, mu = 3), footprint (node extents at the nominal load). From the design: geometry, rim, tread, operating. Assumed (not computed): rolling_circumference = 2 pi (R_free - d_nom / 3); belt profile flat; belt_fraction 0.7; friction tables (mu 1.0 as the FE vertical cases); rolling curves = the static flat curve x 1.00 at 10 km/h and x 1.05 at 100 km/h."
