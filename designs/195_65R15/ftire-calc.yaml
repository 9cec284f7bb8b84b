# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "195/65 R15 91H"
  name: "generic 195/65 R15 91H touring tire built from the passenger_car template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 1.951451974619811  # m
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
        frequency: 40.16199231955027  # Hz
        damping_ratio: 0.02099174705205792  # -
      out_of_plane_rotation:
        frequency: 42.382139943477846  # Hz
        damping_ratio: 0.026821682101753935  # -
      in_plane_rotation:
        frequency: 45.54417420064567  # Hz
        damping_ratio: 0.03276542869118816  # -
      in_plane_translation:
        frequency: 75.80583299682849  # Hz
        damping_ratio: 0.023287099777642078  # -
      out_of_plane_bending_2:
        frequency: 79.01773351636663  # Hz
        damping_ratio: 0.02210200333934954  # -
      in_plane_bending_2:
        frequency: 96.65105723581169  # Hz
        damping_ratio: 0.015964152376069237  # -
      in_plane_bending_3:
        frequency: 114.57835786390133  # Hz
        damping_ratio: 0.013030707015602936  # -
      out_of_plane_bending_3:
        frequency: 116.77926960333012  # Hz
        damping_ratio: 0.01908119797421739  # -
      in_plane_bending_4:
        frequency: 132.0432683966162  # Hz
        damping_ratio: 0.01336112729869212  # -
      out_of_plane_bending_4:
        frequency: 137.8996478492351  # Hz
        damping_ratio: 0.01973880661410704  # -
      in_plane_bending_5:
        frequency: 147.97161324806956  # Hz
        damping_ratio: 0.016529563952053246  # -
      out_of_plane_bending_5:
        frequency: 150.95724551534124  # Hz
        damping_ratio: 0.023081835730018298  # -
      out_of_plane_bending_6:
        frequency: 161.34069846821515  # Hz
        damping_ratio: 0.028686912586060966  # -
      in_plane_bending_6:
        frequency: 161.67471724364742  # Hz
        damping_ratio: 0.022801973845383797  # -
      out_of_plane_bending_7:
        frequency: 171.60904943147432  # Hz
        damping_ratio: 0.036071050981946025  # -
      in_plane_bending_7:
        frequency: 173.60107160587626  # Hz
        damping_ratio: 0.03184161187831262  # -
  - pressure: 179999.99999999997  # Pa
    modes:
      out_of_plane_translation:
        frequency: 37.13584161665403  # Hz
        damping_ratio: 0.021613404374020654  # -
      out_of_plane_rotation:
        frequency: 39.49391651389324  # Hz
        damping_ratio: 0.028975234814717764  # -
      in_plane_rotation:
        frequency: 43.09054870075882  # Hz
        damping_ratio: 0.03617174389989513  # -
      in_plane_translation:
        frequency: 71.02913406940014  # Hz
        damping_ratio: 0.025607650786870835  # -
      out_of_plane_bending_2:
        frequency: 73.55378319481551  # Hz
        damping_ratio: 0.024611432330734623  # -
      in_plane_bending_2:
        frequency: 89.15311557190952  # Hz
        damping_ratio: 0.018076783463990713  # -
      in_plane_bending_3:
        frequency: 104.71174483731855  # Hz
        damping_ratio: 0.015050649513430572  # -
      out_of_plane_bending_3:
        frequency: 107.84889970114904  # Hz
        damping_ratio: 0.021573722254398693  # -
      in_plane_bending_4:
        frequency: 120.28142961426583  # Hz
        damping_ratio: 0.015542117300801583  # -
      out_of_plane_bending_4:
        frequency: 126.9791474139677  # Hz
        damping_ratio: 0.022513244049828723  # -
      in_plane_bending_5:
        frequency: 135.07343708009194  # Hz
        damping_ratio: 0.018985525166834098  # -
      out_of_plane_bending_5:
        frequency: 139.24799541419344  # Hz
        damping_ratio: 0.026283720114167474  # -
      in_plane_bending_6:
        frequency: 148.69134875433423  # Hz
        damping_ratio: 0.02541938575072377  # -
      out_of_plane_bending_6:
        frequency: 149.70414783535676  # Hz
        damping_ratio: 0.032297884977274434  # -
      out_of_plane_bending_7:
        frequency: 160.72135263760802  # Hz
        damping_ratio: 0.03980048098347634  # -
      in_plane_bending_7:
        frequency: 161.60632231549553  # Hz
        damping_ratio: 0.03437682890891675  # -
static:
  - pressure: 229999.99999999997  # Pa
    flat:
      deflection: [0.004571633841804539, 0.010680217728283748, 0.015519130824289101, 0.020334919492419265, 0.0250972555860952, 0.029620378312593704]  # m
      fz: [942.2645839088667, 2452.420758075229, 3652.993584416724, 4856.736305865376, 6091.436227038486, 7237.456973475011]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004571633841804539, 0.00864906509158109, 0.012259181169459739, 0.01629797533251817, 0.020978701060081713, 0.027696186194806478]  # m
      fz: [883.7821547662802, 1751.5937671141203, 2457.11338471278, 3170.7873660036657, 3895.335303549726, 4824.818934860233]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004571633841804539, 0.01023545909303932, 0.01534021780234928, 0.02039099280192856, 0.026381144287382773, 0.03257480178448707]  # m
      fz: [670.6483286186703, 1572.754992499297, 2392.316498297557, 3113.758619200243, 4134.339893935517, 4825.058843168374]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.004444008706048704, 0.019265166653285027, 0.02399001951410261, 0.027880698070092937, 0.03140230856031085, 0.03487089502724985]  # m
      fz: [409.4665250310253, 3410.583185594376, 4513.330138280479, 5482.6887123699225, 6361.647681041405, 7238.014513338071]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004444008706048704, 0.015412219498579582, 0.019979485799403385, 0.02416752576044027, 0.028347192022074714, 0.03356443525951747]  # m
      fz: [361.68203323844216, 2036.0723663364995, 2779.60678088451, 3462.3145388955286, 4097.303984804167, 4824.907397102119]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.004571633841804539, 0.010680217728283748, 0.015519130824289101, 0.020334919492419265, 0.0250972555860952, 0.029620378312593704]  # m
        fz: [942.2645839088667, 2452.420758075229, 3652.993584416724, 4856.736305865376, 6091.436227038486, 7237.456973475011]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.004571633841804539, 0.010680217728283748, 0.015519130824289101, 0.020334919492419265, 0.0250972555860952, 0.029620378312593704]  # m
        fz: [989.3778131043101, 2575.0417959789906, 3835.6432636375603, 5099.573121158645, 6396.008038390411, 7599.329822148762]  # N
    lateral_stiffness: 135016.0404211964  # N/m
    longitudinal_stiffness: 319655.80601930857  # N/m
    torsional_stiffness: 4614.925553414896  # N m/rad
    footprint:
      length: 0.14660914688605425  # m
      width: 0.14780338939806453  # m
  - pressure: 179999.99999999997  # Pa
    flat:
      deflection: [0.004566850317765589, 0.011775119545837952, 0.017609565215239383, 0.02359567474439186, 0.029218092777063297, 0.03468083281994822]  # m
      fz: [813.938614804284, 2329.7731328138966, 3533.24211283856, 4820.118292394203, 6014.5931072089725, 7237.505190514064]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004566850317765589, 0.00936665312704071, 0.013821536518870782, 0.019024309687968362, 0.025663093363480736, 0.035675825972459524]  # m
      fz: [771.377070979852, 1631.5522060286858, 2340.6332840384775, 3040.0574357704027, 3803.942979939723, 4824.771300140583]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004566850317765589, 0.011114485932244431, 0.017170039366852265, 0.02353131871419831, 0.030220577347629354, 0.03609528889585531]  # m
      fz: [590.6724571487339, 1491.711441933996, 2294.6309157441315, 3110.059003045399, 3681.9520235628556, 4825.008325020236]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.004445845880069645, 0.02191456239698189, 0.02748949897195042, 0.03192370510627398, 0.03619201503570717, 0.040207839753997984]  # m
      fz: [350.55027681540383, 3375.715542437826, 4516.181214092229, 5446.491161990509, 6360.062232333994, 7237.042733857713]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.004445845880069645, 0.01739333694000742, 0.022866560403430367, 0.028140254135408375, 0.033777230762425725, 0.041884312799130886]  # m
      fz: [310.0633535193631, 1987.9180044197628, 2717.1263065580233, 3388.9003838212493, 4022.1106504426766, 4824.919313799312]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.004566850317765589, 0.011775119545837952, 0.017609565215239383, 0.02359567474439186, 0.029218092777063297, 0.03468083281994822]  # m
        fz: [813.938614804284, 2329.7731328138966, 3533.24211283856, 4820.118292394203, 6014.5931072089725, 7237.505190514064]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.004566850317765589, 0.011775119545837952, 0.017609565215239383, 0.02359567474439186, 0.029218092777063297, 0.03468083281994822]  # m
        fz: [854.6355455444983, 2446.2617894545915, 3709.904218480488, 5061.124207013913, 6315.322762569422, 7599.380450039768]  # N
    lateral_stiffness: 116817.32305200794  # N/m
    longitudinal_stiffness: 291815.5187233277  # N/m
    torsional_stiffness: 4831.250689240992  # N m/rad
    footprint:
      length: 0.14707400753798033  # m
      width: 0.14789797623740525  # m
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
