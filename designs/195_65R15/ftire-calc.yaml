# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "195/65 R15 91H"
  name: "generic 195/65 R15 91H touring tire built from the passenger_car template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 1.9509688813739123  # m
  overall_diameter: 0.6344  # m
  section_width: 0.1960324369144282  # m
  rim_diameter: 0.3802  # m
  rim_width: 0.1524  # m
  tread_width: 0.15  # m
  tread_depth:
    y: [-0.075, -0.055, 0.0, 0.055, 0.075]  # m
    depth: [0.0075, 0.008, 0.008, 0.008, 0.0075]  # m
  cap_base_height: 0.002  # m
  belt_profile:
    y: [-0.075, -0.056249999999999994, -0.0375, -0.01875, 0.0, 0.01875, 0.0375, 0.056249999999999994, 0.075]  # m
    drop: [0.005146052688113356, 0.001782967439484362, 0.0010368178603746836, 0.0004105979699259299, 0.0, 0.0004105979699259299, 0.0010368178603746836, 0.001782967439484362, 0.005146052688113356]  # m
mass:
  total: 8.878366351121423  # kg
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
  - pressure: 229999.99999999997  # Pa
    modes:
      out_of_plane_translation:
        frequency: 37.43043666042601  # Hz
        damping_ratio: 0.016451593334299443  # -
      out_of_plane_rotation:
        frequency: 40.427144019102194  # Hz
        damping_ratio: 0.022992404660691603  # -
      in_plane_rotation:
        frequency: 45.55620311572125  # Hz
        damping_ratio: 0.03272526240181263  # -
      in_plane_translation:
        frequency: 74.6431464851617  # Hz
        damping_ratio: 0.021813297028554546  # -
      out_of_plane_bending_2:
        frequency: 78.21676051527622  # Hz
        damping_ratio: 0.02111730816501069  # -
      in_plane_bending_2:
        frequency: 96.01244098292622  # Hz
        damping_ratio: 0.01529261796796633  # -
      in_plane_bending_3:
        frequency: 114.11362831258904  # Hz
        damping_ratio: 0.01240237288014516  # -
      out_of_plane_bending_3:
        frequency: 116.04154056109424  # Hz
        damping_ratio: 0.01791063092919274  # -
      in_plane_bending_4:
        frequency: 131.36828893690188  # Hz
        damping_ratio: 0.012446878716684139  # -
      out_of_plane_bending_4:
        frequency: 136.70128417951875  # Hz
        damping_ratio: 0.017997779672019737  # -
      in_plane_bending_5:
        frequency: 146.66837531706503  # Hz
        damping_ratio: 0.015445256017699591  # -
      out_of_plane_bending_5:
        frequency: 148.97342994612586  # Hz
        damping_ratio: 0.02114920316179536  # -
      out_of_plane_bending_6:
        frequency: 158.421077960725  # Hz
        damping_ratio: 0.027288736023568707  # -
      in_plane_bending_6:
        frequency: 159.36949091704963  # Hz
        damping_ratio: 0.022091750166285867  # -
      out_of_plane_bending_7:
        frequency: 167.89830843678706  # Hz
        damping_ratio: 0.035802896367208535  # -
      in_plane_bending_7:
        frequency: 170.26087073107055  # Hz
        damping_ratio: 0.03206755937931928  # -
  - pressure: 179999.99999999997  # Pa
    modes:
      out_of_plane_translation:
        frequency: 34.507429423962925  # Hz
        damping_ratio: 0.016678829948562318  # -
      out_of_plane_rotation:
        frequency: 37.52552837178186  # Hz
        damping_ratio: 0.024941814202558203  # -
      in_plane_rotation:
        frequency: 43.110084745927125  # Hz
        damping_ratio: 0.03611467899343628  # -
      in_plane_translation:
        frequency: 69.80584665469468  # Hz
        damping_ratio: 0.02395679700580588  # -
      out_of_plane_bending_2:
        frequency: 72.71152444762426  # Hz
        damping_ratio: 0.02340488890339347  # -
      in_plane_bending_2:
        frequency: 88.48545178307901  # Hz
        damping_ratio: 0.017205411428799396  # -
      in_plane_bending_3:
        frequency: 104.20212401257095  # Hz
        damping_ratio: 0.014186206353914443  # -
      out_of_plane_bending_3:
        frequency: 107.01376092807386  # Hz
        damping_ratio: 0.02000109863262432  # -
      in_plane_bending_4:
        frequency: 119.53275679743365  # Hz
        damping_ratio: 0.014335886220346188  # -
      out_of_plane_bending_4:
        frequency: 125.6228323822942  # Hz
        damping_ratio: 0.020264414787583302  # -
      in_plane_bending_5:
        frequency: 133.7139627805959  # Hz
        damping_ratio: 0.017577585518492676  # -
      out_of_plane_bending_5:
        frequency: 137.1101286679336  # Hz
        damping_ratio: 0.023819329209555214  # -
      in_plane_bending_6:
        frequency: 146.44830295176797  # Hz
        damping_ratio: 0.02431011751289012  # -
      out_of_plane_bending_6:
        frequency: 146.73376717952632  # Hz
        damping_ratio: 0.030314378552482965  # -
      out_of_plane_bending_7:
        frequency: 157.10334973384784  # Hz
        damping_ratio: 0.03865065235695152  # -
      in_plane_bending_7:
        frequency: 158.48765169126142  # Hz
        damping_ratio: 0.03390035270669342  # -
static:
  - pressure: 229999.99999999997  # Pa
    flat:
      deflection: [0.004571663079057826, 0.010738509633201498, 0.015633616921215673, 0.020525026583376054, 0.025389359799653177, 0.03001423099057773]  # m
      fz: [934.5169989503364, 2444.172989136857, 3643.1840161634486, 4845.727136889851, 6085.33566777566, 7237.4466989893535]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004571663079057826, 0.008686652184448054, 0.012319128027068891, 0.016402157886649893, 0.021114986320372675, 0.02796549448223946]  # m
      fz: [877.1868486147682, 1748.4821982172255, 2452.151911993413, 3169.350392597539, 3891.3594846720466, 4824.784937311704]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004571663079057826, 0.010272512745341657, 0.015414138498678231, 0.02049767513437994, 0.026514414859266255, 0.03272518408675555]  # m
      fz: [666.8984592051763, 1569.338536449696, 2390.209435740446, 3113.3113462526303, 4133.128513387769, 4825.053188110873]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.004444110277570013, 0.019397264433488326, 0.024188936538357537, 0.028139450630956676, 0.03173588723735737, 0.035273576993578665]  # m
      fz: [406.0635832883241, 3399.96725150479, 4504.8138394113475, 5473.596032131524, 6356.944120288385, 7237.499402057584]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004444110277570013, 0.015502104460252839, 0.02009564149007037, 0.024313830276499915, 0.028530472500368654, 0.03385080747989775]  # m
      fz: [358.97148933650544, 2036.9097373904237, 2779.4375142044096, 3461.4583808510924, 4093.62943921492, 4824.8809290640065]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.004571663079057826, 0.010738509633201498, 0.015633616921215673, 0.020525026583376054, 0.025389359799653177, 0.03001423099057773]  # m
        fz: [934.5169989503364, 2444.172989136857, 3643.1840161634486, 4845.727136889851, 6085.33566777566, 7237.4466989893535]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.004571663079057826, 0.010738509633201498, 0.015633616921215673, 0.020525026583376054, 0.025389359799653177, 0.03001423099057773]  # m
        fz: [981.2428488978533, 2566.3816385937, 3825.343216971621, 5088.013493734344, 6389.602451164444, 7599.319033938821]  # N
    lateral_stiffness: 119931.03475606561  # N/m
    longitudinal_stiffness: 317639.99428598676  # N/m
    torsional_stiffness: 4526.408976035587  # N m/rad
    footprint:
      length: 0.14659721983641044  # m
      width: 0.14793303086409906  # m
  - pressure: 179999.99999999997  # Pa
    flat:
      deflection: [0.00456687415612769, 0.011854055119658449, 0.017765345751906067, 0.023872390691336894, 0.029645774761561307, 0.03525635546222328]  # m
      fz: [806.1100377149842, 2321.2458861688046, 3520.523562609214, 4806.350145186, 6009.08617919478, 7237.503949544228]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.00456687415612769, 0.009417242693926398, 0.013900821536127487, 0.01916028745914238, 0.025854591862648435, 0.03623824376011254]  # m
      fz: [764.6130784288018, 1628.9820140000697, 2336.1982395567725, 3038.134940138177, 3794.203609163182, 4824.669565002153]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.00456687415612769, 0.011166565678450025, 0.017268182037807032, 0.023670964688536546, 0.030389777584246942, 0.036292424692936434]  # m
      fz: [586.5825421044099, 1488.7339374304343, 2293.0264815039177, 3110.130431939338, 3685.3992278361466, 4825.007785959065]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.004445915756557928, 0.02209281151933414, 0.027759643377244472, 0.03229495481113363, 0.03666323864934656, 0.04079506211070894]  # m
      fz: [347.1857822490451, 3363.308806300353, 4502.449389354765, 5437.080137843435, 6355.819956960145, 7237.0545160844395]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004445915756557928, 0.017495461961530977, 0.02301147890436373, 0.028334406567275667, 0.03403389485833896, 0.042460546881758425]  # m
      fz: [307.797690550897, 1986.5608134281626, 2715.3029331686093, 3386.8631043574205, 4014.228101313832, 4824.887202196694]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.00456687415612769, 0.011854055119658449, 0.017765345751906067, 0.023872390691336894, 0.029645774761561307, 0.03525635546222328]  # m
        fz: [806.1100377149842, 2321.2458861688046, 3520.523562609214, 4806.350145186, 6009.08617919478, 7237.503949544228]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.00456687415612769, 0.011854055119658449, 0.017765345751906067, 0.023872390691336894, 0.029645774761561307, 0.03525635546222328]  # m
        fz: [846.4155396007334, 2437.308180477245, 3696.5497407396747, 5046.6676524453005, 6309.540488154519, 7599.37914702144]  # N
    lateral_stiffness: 103022.43792100929  # N/m
    longitudinal_stiffness: 290321.11569589254  # N/m
    torsional_stiffness: 4757.867444403568  # N m/rad
    footprint:
      length: 0.1471546356693662  # m
      width: 0.14764441171046144  # m
operating:
  nominal_pressure: 229999.99999999997  # Pa
  nominal_load: 4825.0  # N
  ambient_temperature: 293.15  # K
discretization:
  belt_segments: 100
  contact_lines: 16
  contact_spacing: 0.002  # m
  contact_placement: parallel
  random_seed: 1
  max_rim_rotation_per_step: 0.017453292519943295  # rad
provenance:
  tool: "fetire-calc run"
  version: "0.1.0"
  date: "2026-12-18"
  inputs:
    - path: "designs/195_65R15/design.yaml"
      sha256: "e05f468e1d408ff73fe20a69d0cab948a061b99d9ad78942284bec00993a8e61"
    - path: "templates/passenger_car.yaml"
      sha256: "b43e66f364c4193d354e80be4ff9d1d4cd7876c3a1bb131e872802abe7ef0039"
  assumed: ["geometry.rolling_circumference", "mass.belt_fraction", "friction.adhesion", "friction.sliding", "static[0].rolling", "static[1].rolling"]
  notes: "Computed by the FTire/calc cycle from the FE tire (FETire) of the design: mesh 72 x 25, 11880 DOF, at 2.3 bar and 1.8 bar. Computed: mass.total (FE mesh), modal (FETire/modal, named modes, modal strain energy damping), static flat, cleat_transversal, cleat_longitudinal, camber_flat, camber_cleat (FETire/static, load control), lateral/longitudinal/torsional stiffness (secant over the tangential travel at the nominal load, mu = 3), footprint (node extents at the nominal load). From the design: geometry, rim, tread, operating. Assumed (not computed): rolling_circumference = 2 pi (R_free - d_nom / 3); belt profile flat; belt_fraction 0.7; friction tables (mu 1.0 as the FE vertical cases); rolling curves = the static flat curve x 1.00 at 10 km/h and x 1.05 at 100 km/h."
