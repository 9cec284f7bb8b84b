# FTire tire data file, schema version 1 (docs/data-file.md).
# Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.
# Preprocessed internal data, if any, follows as a second document after a line ---.
schema_version: 1
identification:
  size: "225/45 R17 91W"
  name: "generic 225/45 R17 91W ultra-high-performance tire built from the passenger_car template (computed by fetire-calc run)"
geometry:
  rolling_circumference: 1.9583947499709735  # m
  overall_diameter: 0.6344  # m
  section_width: 0.22560074672171238  # m
  rim_diameter: 0.431  # m
  rim_width: 0.1905  # m
  tread_width: 0.185  # m
  tread_depth:
    y: [-0.0925, -0.07, 0.0, 0.07, 0.0925]  # m
    depth: [0.0075, 0.008, 0.008, 0.008, 0.0075]  # m
  cap_base_height: 0.002  # m
  belt_profile:
    y: [-0.0925, -0.06937499999999999, -0.04625, -0.023125, 0.0, 0.023125, 0.04625, 0.06937499999999999, 0.0925]  # m
    drop: [0.006877034367478552, 0.00266021583935494, 0.001478224659634042, 0.0005471889955616649, 0.0, 0.0005471889955616649, 0.001478224659634042, 0.00266021583935494, 0.006877034367478552]  # m
mass:
  total: 9.55045959124528  # kg
  belt_fraction: 0.7  # -
tread:
  rubber_modulus: 6e+06  # Pa
  net_to_gross: 0.72  # -
  rubber_loss_factor: 0.2  # -
friction:
  adhesion: 1.0  # -
  sliding:
    sliding_speed: [0.0, 1.0, 10.0, 30.0]  # m/s
    mu: [1.0, 0.95, 0.85, 0.7]  # -
modal:
  - pressure: 260000.0  # Pa
    modes:
      out_of_plane_translation:
        frequency: 39.26802611677154  # Hz
        damping_ratio: 0.02017607371397339  # -
      out_of_plane_rotation:
        frequency: 46.1883373641685  # Hz
        damping_ratio: 0.0267970046570816  # -
      in_plane_rotation:
        frequency: 50.88687781888323  # Hz
        damping_ratio: 0.0368953289160748  # -
      in_plane_translation:
        frequency: 75.1052816519835  # Hz
        damping_ratio: 0.026156267270269044  # -
      out_of_plane_bending_2:
        frequency: 90.49836290302609  # Hz
        damping_ratio: 0.021448428278209607  # -
      in_plane_bending_2:
        frequency: 98.73572885457106  # Hz
        damping_ratio: 0.016754559027252394  # -
      in_plane_bending_3:
        frequency: 122.75708039908675  # Hz
        damping_ratio: 0.012197671100283105  # -
      out_of_plane_bending_3:
        frequency: 131.38637775845152  # Hz
        damping_ratio: 0.017331625174982716  # -
      in_plane_bending_4:
        frequency: 147.00956779283064  # Hz
        damping_ratio: 0.010651973723796252  # -
      out_of_plane_bending_4:
        frequency: 156.26378395659233  # Hz
        damping_ratio: 0.01599029588487741  # -
      in_plane_bending_5:
        frequency: 169.46193440082897  # Hz
        damping_ratio: 0.011410835822081323  # -
      out_of_plane_bending_5:
        frequency: 173.4647080156328  # Hz
        damping_ratio: 0.016821854732505127  # -
      out_of_plane_bending_6:
        frequency: 186.54875377804046  # Hz
        damping_ratio: 0.019995093062040118  # -
      in_plane_bending_6:
        frequency: 187.6637845241555  # Hz
        damping_ratio: 0.015657767752402647  # -
      out_of_plane_bending_7:
        frequency: 196.71917699999264  # Hz
        damping_ratio: 0.026150288991925997  # -
      in_plane_bending_7:
        frequency: 199.50722598293132  # Hz
        damping_ratio: 0.024510191816460507  # -
  - pressure: 210000.0  # Pa
    modes:
      out_of_plane_translation:
        frequency: 36.54708726403163  # Hz
        damping_ratio: 0.020439304652404313  # -
      out_of_plane_rotation:
        frequency: 43.33840509078529  # Hz
        damping_ratio: 0.028579747800654903  # -
      in_plane_rotation:
        frequency: 48.70397925405017  # Hz
        damping_ratio: 0.0398473034980401  # -
      in_plane_translation:
        frequency: 71.04736802822619  # Hz
        damping_ratio: 0.02821159014082322  # -
      out_of_plane_bending_2:
        frequency: 84.80891436417296  # Hz
        damping_ratio: 0.02355959399916161  # -
      in_plane_bending_2:
        frequency: 91.93082916962906  # Hz
        damping_ratio: 0.01858189722267167  # -
      in_plane_bending_3:
        frequency: 113.2320441513543  # Hz
        damping_ratio: 0.013780341779574478  # -
      out_of_plane_bending_3:
        frequency: 122.30523113492865  # Hz
        damping_ratio: 0.01927601021934637  # -
      in_plane_bending_4:
        frequency: 135.03381510670266  # Hz
        damping_ratio: 0.012191475425405418  # -
      out_of_plane_bending_4:
        frequency: 144.9227694996224  # Hz
        damping_ratio: 0.01798443661797066  # -
      in_plane_bending_5:
        frequency: 155.60950146397383  # Hz
        damping_ratio: 0.013012278931443851  # -
      out_of_plane_bending_5:
        frequency: 160.77860439999742  # Hz
        damping_ratio: 0.019017756554680892  # -
      in_plane_bending_6:
        frequency: 173.16743397471348  # Hz
        damping_ratio: 0.017159128447088064  # -
      out_of_plane_bending_6:
        frequency: 173.37631739524716  # Hz
        damping_ratio: 0.022466642928236698  # -
      out_of_plane_bending_7:
        frequency: 184.05010800608048  # Hz
        damping_ratio: 0.028783963545379775  # -
      in_plane_bending_7:
        frequency: 186.1841765384478  # Hz
        damping_ratio: 0.025923887995930324  # -
static:
  - pressure: 260000.0  # Pa
    flat:
      deflection: [0.003515836388444255, 0.009291613268812369, 0.01343358070031533, 0.01727722532309295, 0.021143766743142216, 0.02481419835815838]  # m
      fz: [785.4942175947544, 2453.3216088217946, 3717.663845378082, 4886.301472216504, 6079.9031144100345, 7236.84145558435]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003515836388444255, 0.007404620298724639, 0.010445839803964335, 0.01347455304393919, 0.01663226037878488, 0.020427772328218005]  # m
      fz: [738.8541332359295, 1728.6680691336237, 2505.1458569200877, 3257.080443633982, 3997.9845786984224, 4824.969419343577]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.003515836388444255, 0.008455686137186356, 0.012772549345141621, 0.01750437293364107, 0.021691735082658786, 0.026323411007911503]  # m
      fz: [601.2354913971516, 1540.7805789139659, 2306.622746955488, 3215.826069894475, 3820.945631045027, 4824.830583721825]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0033327459605756566, 0.018663377379223675, 0.022227430711591594, 0.0251894487137108, 0.02788149823081041, 0.03046621639476413]  # m
      fz: [300.46487149909274, 3894.938347756466, 4851.803029418181, 5698.4814720657705, 6480.586955927052, 7237.496281929838]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0033327459605756566, 0.014725828964869517, 0.018062230771830518, 0.021076802934922336, 0.02398311434522138, 0.02703316248810042]  # m
      fz: [266.68307951491005, 2365.9568303741057, 3028.661004778405, 3642.1280846919058, 4223.597349139893, 4825.00702789945]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.003515836388444255, 0.009291613268812369, 0.01343358070031533, 0.01727722532309295, 0.021143766743142216, 0.02481419835815838]  # m
        fz: [785.4942175947544, 2453.3216088217946, 3717.663845378082, 4886.301472216504, 6079.9031144100345, 7236.84145558435]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.003515836388444255, 0.009291613268812369, 0.01343358070031533, 0.01727722532309295, 0.021143766743142216, 0.02481419835815838]  # m
        fz: [824.7689284744922, 2575.9876892628845, 3903.547037646986, 5130.61654582733, 6383.898270130537, 7598.683528363568]  # N
    lateral_stiffness: 166018.41503020065  # N/m
    longitudinal_stiffness: 404214.1485040575  # N/m
    torsional_stiffness: 5555.48234780777  # N m/rad
    footprint:
      length: 0.12172957728433675  # m
      width: 0.18186329471191445  # m
  - pressure: 210000.0  # Pa
    flat:
      deflection: [0.0035107357183795165, 0.010194078940421005, 0.015053963847224823, 0.01965736951090919, 0.02425068869911827, 0.028696246382460166]  # m
      fz: [688.0775277892775, 2363.6980379957586, 3632.3636683967425, 4835.833719615907, 6072.682390144011, 7237.51599640215]  # N
    cleat_transversal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0035107357183795165, 0.008012420443802805, 0.01159572759180756, 0.015323603169507729, 0.01926992383636869, 0.024493638081958487]  # m
      fz: [651.0317883930189, 1648.6413141662483, 2419.4085482593405, 3191.1251329195015, 3933.820886160126, 4824.890310254018]  # N
    cleat_longitudinal:
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0035107357183795165, 0.009063718013068446, 0.01412434329571557, 0.0194933137967866, 0.024652402632195824, 0.032641600429376694]  # m
      fz: [541.6130875657566, 1463.69589151669, 2267.299103649481, 3142.6794157750633, 3939.9733049894962, 4825.212215472078]  # N
    camber_flat:
      camber: 0.10471975511965977  # rad
      deflection: [0.0033321228513885893, 0.0186598879677761, 0.023539867827499936, 0.02752227895643491, 0.03109978724212102, 0.03450386364390896]  # m
      fz: [263.14904578911836, 3330.8195274765862, 4463.777299211215, 5455.577600810134, 6351.038238056683, 7237.4961192779565]  # N
    camber_cleat:
      camber: 0.10471975511965977  # rad
      cleat:
        width: 0.02  # m
        height: 0.02  # m
        profile: rect
        edge: 0.0  # m
      deflection: [0.0033321228513885893, 0.01652245066380489, 0.020436523370930142, 0.023985264198135813, 0.02758850722584424, 0.03133335227166713]  # m
      fz: [232.0528261445943, 2332.2115866008708, 3002.3185430221583, 3603.7213931860024, 4203.091894279415, 4824.988084992694]  # N
    rolling:
      - speed: 2.7777777777777777  # m/s
        deflection: [0.0035107357183795165, 0.010194078940421005, 0.015053963847224823, 0.01965736951090919, 0.02425068869911827, 0.028696246382460166]  # m
        fz: [688.0775277892775, 2363.6980379957586, 3632.3636683967425, 4835.833719615907, 6072.682390144011, 7237.51599640215]  # N
      - speed: 27.77777777777778  # m/s
        deflection: [0.0035107357183795165, 0.010194078940421005, 0.015053963847224823, 0.01965736951090919, 0.02425068869911827, 0.028696246382460166]  # m
        fz: [722.4814041787414, 2481.8829398955468, 3813.98185181658, 5077.625405596703, 6376.316509651212, 7599.391796222259]  # N
    lateral_stiffness: 144099.89241747998  # N/m
    longitudinal_stiffness: 377420.7117718216  # N/m
    torsional_stiffness: 5725.320116562699  # N m/rad
    footprint:
      length: 0.12140456657779936  # m
      width: 0.1817687422203136  # m
operating:
  nominal_pressure: 260000.0  # Pa
  nominal_load: 4825.0  # N
  ambient_temperature: 293.15  # K
discretization:
  belt_segments: 100
  contact_lines: 20
  contact_spacing: 0.002  # m
  contact_placement: parallel
  random_seed: 1
  max_rim_rotation_per_step: 0.017453292519943295  # rad
provenance:
  tool: "fetire-calc run"
  version: "0.1.0"
  date: "2026-12-18"
  inputs:
    - path: "designs/225_45R17/design.yaml"
      sha256: "7dc78856715418824719c230e9f33f5c5c02b602710562fa1f87011ebaa7396a"
    - path: "templates/passenger_car.yaml"
      sha256: "b43e66f364c4193d354e80be4ff9d1d4cd7876c3a1bb131e872802abe7ef0039"
  assumed: ["geometry.rolling_circumference", "mass.belt_fraction", "friction.adhesion", "friction.sliding", "static[0].rolling", "static[1].rolling"]
  notes: "Computed by the FTire/calc cycle from the FE tire (FETire) of the design: mesh 72 x 25, 11880 DOF, at 2.6 bar and 2.1 bar. Computed: mass.total (FE mesh), modal (FETire/modal, named modes, modal strain energy damping), static flat, cleat_transversal, cleat_longitudinal, camber_flat, camber_cleat (FETire/static, load control), lateral/longitudinal/torsional stiffness (secant over the tangential travel at the nominal load, mu = 3), footprint (node extents at the nominal load). From the design: geometry, rim, tread, operating. Assumed (not computed): rolling_circumference = 2 pi (R_free - d_nom / 3); belt profile flat; belt_fraction 0.7; friction tables (mu 1.0 as the FE vertical cases); rolling curves = the static flat curve x 1.00 at 10 km/h and x 1.05 at 100 km/h."
---
# Preprocessed internal data, written by preprocessing: current while
# basic_data_sha256 is the SHA-256 of the first document's bytes and the preprocessing
# version matches. Values are SI; their meaning is documented by the model.
preprocessed:
  basic_data_sha256: "d752827b3d9c6034fa45ab790b466b2178feeabdf8f0040eaa1b26bbb7825f82"
  preprocessing_version: "1"
  hand_parameterized: false
  internal:
    belt_radius_m: 0.30569999999999997
    belt_width_m: 0.1739
    belt_pressure_width_m: 0.10540405462115991
    belt_pressure_width_pressure_sensitivity: -0.6801593371166094
    belt_mass_kg: 6.685321713871696
    belt_reference_pressure_pa: 260000.0
    belt_radial_stiffness_n_m2: 144613.2037777661
    belt_radial_stiffness_quadratic_n_m3: 19060900.864207607
    belt_radial_stiffness_cubic_n_m4: 0.0
    belt_radial_damping_n_s_m2: 89.8135584440846
    belt_radial_maxwell_stiffness_n_m2: 7230.660188888305
    belt_radial_maxwell_damping_n_s_m2: 14.46132037777661
    belt_radial_friction_stiffness_n_m2: 1054520.8428712466
    belt_radial_friction_force_n_m: 1054.5208428712467
    belt_radial_pressure_sensitivity: 4.539004929697899
    belt_radial_damping_pressure_sensitivity: -0.04005885762238704
    belt_radial_friction_stiffness_pressure_sensitivity: 0.03940609613581656
    belt_radial_stiffness_quadratic_pressure_sensitivity: -0.07293827885467677
    belt_radial_friction_force_pressure_sensitivity: 0.039406096135817144
    belt_tangential_stiffness_n_m2: 355810.1656070261
    belt_tangential_stiffness_quadratic_n_m3: 0.0
    belt_tangential_stiffness_cubic_n_m4: 0.0
    belt_tangential_damping_n_s_m2: 82.11718630396733
    belt_tangential_maxwell_stiffness_n_m2: 0.0
    belt_tangential_maxwell_damping_n_s_m2: 0.0
    belt_tangential_friction_stiffness_n_m2: 0.0
    belt_tangential_friction_force_n_m: 0.0
    belt_tangential_pressure_sensitivity: 0.43656082145415775
    belt_tangential_damping_pressure_sensitivity: -0.17513696728803377
    belt_tangential_friction_stiffness_pressure_sensitivity: 0.43656082145415775
    belt_tangential_stiffness_quadratic_pressure_sensitivity: 0.43656082145415775
    belt_tangential_friction_force_pressure_sensitivity: 0.0
    belt_lateral_stiffness_n_m2: 211877.52119650983
    belt_lateral_stiffness_quadratic_n_m3: 0.0
    belt_lateral_stiffness_cubic_n_m4: 0.0
    belt_lateral_damping_n_s_m2: 34.6523422752397
    belt_lateral_maxwell_stiffness_n_m2: 0.0
    belt_lateral_maxwell_damping_n_s_m2: 0.0
    belt_lateral_friction_stiffness_n_m2: 0.0
    belt_lateral_friction_force_n_m: 0.0
    belt_lateral_pressure_sensitivity: 0.6956643885866447
    belt_lateral_damping_pressure_sensitivity: 0.2971737385241443
    belt_lateral_friction_stiffness_pressure_sensitivity: 0.6956643885866447
    belt_lateral_stiffness_quadratic_pressure_sensitivity: 0.6956643885866447
    belt_lateral_friction_force_pressure_sensitivity: 0.0
    belt_torsion_to_rim_stiffness_n_rad: 0.0
    belt_torsion_to_rim_damping_n_s_rad: 1.7768445495270089
    belt_torsion_to_rim_pressure_sensitivity: 0.0
    belt_torsion_to_rim_damping_pressure_sensitivity: -0.5776760178110283
    belt_bending_to_rim_stiffness_n_rad: 1581.1234293520477
    belt_bending_to_rim_damping_n_s_rad: 0.0
    belt_bending_to_rim_pressure_sensitivity: 0.10915419203036893
    belt_bending_to_rim_damping_pressure_sensitivity: 0.0
    belt_extension_stiffness_n: 3478000.0
    belt_extension_pressure_sensitivity: 0.0
    belt_in_plane_bending_stiffness_n_m2: 182.4007826017391
    belt_in_plane_bending_pressure_sensitivity: 1.1795863305224592
    belt_out_of_plane_bending_stiffness_n_m2: 1246.5650770962964
    belt_out_of_plane_bending_pressure_sensitivity: -0.0
    belt_torsion_stiffness_n_m2: 112.88103351559806
    belt_torsion_pressure_sensitivity: -1.5003592376994044
