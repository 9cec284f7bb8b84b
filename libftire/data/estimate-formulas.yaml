# ftire-estimate formula file: the built-in default (`ftire-estimate formulas` prints it).
# Copy it, edit it and pass it with --formulas FILE; or write a short file with
# `defaults: built-in` that lists only what you change. docs/estimate.md explains the reasoning.
#
# Every basic-data item that changes with size is a muparser expression in
#   base        the item's value in the base file (element by element for tables)
# and the influence parameters below. For each symbol X: X_b = base tire, X_t = target,
# X_r = X_t / X_b. SI throughout (m, kg, s, N, Pa gauge, rad).
#   W     [m]    section width          base: geometry.section_width
#   D     [m]    overall diameter       base: geometry.overall_diameter
#   H     [m]    section height         (D - Drim) / 2
#   Drim  [m]    rim diameter           base: geometry.rim_diameter
#   Wrim  [m]    rim width              base: geometry.rim_width
#   m     [kg]   tire mass              base: mass.total
#   Lmax  [N]    rated maximum load     from the load index (LI 91: 615 kg * g_n)
#   vmax  [m/s]  rated maximum speed    from the speed symbol (V: 240 km/h)
#   p     [Pa]   nominal pressure       base: operating.nominal_pressure
#   c     [N/m]  radial stiffness       flat road, nominal pressure, secant Fz/deflection at
#                                       the nominal load (base: from its static flat data)
#   Fn    [N]    nominal load           base: operating.nominal_load
# A target's value comes from, first to last: the family file or --pressure (given); the
# designation (W, H, Drim: the base's value times the ratio of the two designations' nominal
# values, D = D_b + (Drim_t - Drim_b) + 2 (H_t - H_b), so a target equal to the base reproduces
# it exactly; Lmax and vmax from the load index and speed symbol); the `influence` formula
# below (estimated: listed in the output's provenance.assumed).
#
# These parameters are not independent: H follows from D and Drim; mass, rated load and
# stiffness follow from the size. As in FTire/estimate some are provided for completeness only
# (vmax enters no default formula, Lmax only the nominal load): each formula uses the most
# relevant ones, e.g. a frequency is expressed through stiffness and mass rather than size,
# although both change together.
#
# Other names
#   ps_b, ps_t, ps_r   [Pa] pressure of the modal or static data set an item belongs to (base,
#                      target, ratio); outside the sets the nominal pressures p_b, p_t, p_r
#   sp_b       [-]     share of c_b carried by the inflation pressure at p_b: from the base's
#                      flat data at two or more pressures, else settings.assumed_pressure_share
#   d_b, d     [m]     base and target deflection (static force-deflection items; d in fz only)
#   v          [m/s]   rolling speed (static.rolling items)
#   camber     [rad]   camber angle (static.camber_flat, static.camber_cleat items)
#   y_b, y     [m]     base and target lateral position (tread depth and belt profiles; y in
#                      depth and drop only)
#   class_b, class_t   tire class: 0 passenger, 1 light truck metric, 2 light truck flotation,
#                      3 commercial C, 4 truck/bus, 5 motorcycle, 6 temporary spare
#   same_class         1 when class_t == class_b, else 0
#   xl_b, xl_t         1 for extra load / reinforced, else 0
#   runflat_b, runflat_t  1 for run-flat, else 0
# muparser: + - * / ^, sqrt exp ln log10 abs min max sign, a ? b : c, < > <= >= == != && ||, _pi
#
# Sections
#   defaults   none: this file is complete (every item of the base needs a formula);
#              built-in: start from the shipped formulas and replace or add what is listed
#   settings   numbers the tool itself uses
#   influence  the target's value of a parameter when the target does not give it; a file may
#              add parameters as NAME: {base: EXPR, target: EXPR}, given per target in a family
#              file under `values:` (or as a CSV column NAME)
#   variables  helper quantities, NAME: EXPR, evaluated where they are used (so a variable
#              using ps_t has the value of the data set at hand)
#   items      KEY: EXPR, KEY the data-file key path without the set index and without `modes`;
#              in a modal key the mode name may be a pattern with *, the most specific wins
formula_file_version: 1
defaults: none

settings:
  # extrapolation warning when |X_r - 1| exceeds this for W, D, H, p or m (and always for
  # another tire class or construction)
  warn_relative_change: 0.3
  # share of the radial stiffness carried by the inflation pressure at the nominal pressure,
  # used when the base has flat static data at one pressure only (flagged as assumed);
  # passenger car radials carry about 80-90 % by pressure
  assumed_pressure_share: 0.85

influence:
  # rim width: the measuring rim is a fixed fraction of the section width
  Wrim: "Wrim_b * W_r"
  # mass: rubber and cord spread over the tire's surface at a class-typical thickness, the
  # tread band (pi D W) plus two sidewalls (pi D H) weighted by sidewall_mass_weight
  m: "m_b * D_r * (W_t + 2 * sidewall_mass_weight * H_t) / (W_b + 2 * sidewall_mass_weight * H_b)"
  # nominal pressure: that of the base
  p: "p_b"
  # rated load, when the designation has no load index: pressure times footprint area, the
  # footprint length growing as sqrt(D * deflection) at a deflection proportional to H
  Lmax: "Lmax_b * p_r * W_r * sqrt(D_r * H_r)"
  # rated speed, when the designation has no speed symbol: that of the base
  vmax: "vmax_b"
  # nominal load: the same share of the rated load as the base's
  Fn: "Fn_b * Lmax_r"
  # radial stiffness: pressure part plus carcass part, see cm_r
  c: "c_b * cm_r"

variables:
  # areal mass of a sidewall relative to the tread band (no belt, no tread rubber)
  sidewall_mass_weight: "0.25"
  # pressure part of the radial stiffness, c_p p sqrt(W D): the inflated membrane carries the
  # load over a footprint whose size grows with width and diameter
  kp_r: "sqrt(W_r * D_r)"
  # carcass part c_0 (what is left at zero pressure): the sidewalls bend as arches of height H
  # over a footprint of length ~ sqrt(D H), stiffness ~ 1/H per length: ~ sqrt(D / H)
  k0_r: "sqrt(D_r / H_r)"
  # model ratio of the radial stiffness at the nominal pressures, c = c_p p sqrt(W D) + c_0 with
  # the base's split sp_b; written so that it is exactly 1 for a target equal to the base
  cm_r: "1 + sp_b * (kp_r * p_r - 1) + (1 - sp_b) * (k0_r - 1)"
  # pressure share of the target's radial stiffness at its nominal pressure
  sp_t: "sp_b * kp_r * p_r / cm_r"
  # radial stiffness ratio at the data set's pressure: each tire's c(ps) = c (1 + s (ps/p - 1))
  cs_r: "c_r * (1 + sp_t * (ps_t / p_t - 1)) / (1 + sp_b * (ps_b / p_b - 1))"
  # lateral and tangential stiffness: taken to scale as the radial one (same carcass, same
  # pressure share); edit these to give them their own law
  cy_r: "cs_r"
  cx_r: "cs_r"
  # footprint length at nominal load: the chord 2 sqrt(D * deflection), deflection Fn / c
  fl_r: "sqrt(D_r * Fn_r / cs_r)"
  # class-typical new tread depth [m], and the ratio used for tread depth and cap base
  typical_depth_b: "class_b == 0 ? 0.008 : class_b == 1 ? 0.012 : class_b == 2 ? 0.013 : class_b == 3 ? 0.010 : class_b == 4 ? 0.016 : class_b == 5 ? 0.006 : 0.004"
  typical_depth_t: "class_t == 0 ? 0.008 : class_t == 1 ? 0.012 : class_t == 2 ? 0.013 : class_t == 3 ? 0.010 : class_t == 4 ? 0.016 : class_t == 5 ? 0.006 : 0.004"
  td_r: "same_class ? 1 : typical_depth_t / typical_depth_b"

items:
  # geometry: the rolling circumference is pi D times the base's own ratio C / (pi D)
  geometry.rolling_circumference: "base * D_r"
  geometry.overall_diameter: "D_t"
  geometry.section_width: "W_t"
  geometry.rim_diameter: "Drim_t"
  geometry.rim_width: "Wrim_t"
  # tread width and lateral positions across the tread scale with the section width
  geometry.tread_width: "base * W_r"
  # tread depth and the rubber under the grooves: kept within a class, else the classes' ratio
  geometry.tread_depth: "base * td_r"
  geometry.tread_depth.y: "base * W_r"
  geometry.tread_depth.depth: "base * td_r"
  geometry.cap_base_height: "base * td_r"
  # belt contour: a crown of radius ~ D drops y^2 / (2 R) at the lateral position y ~ W
  geometry.belt_profile.y: "base * W_r"
  geometry.belt_profile.drop: "base * W_r^2 / D_r"
  mass.total: "m_t"
  # the share of the mass in the belt is a matter of construction: kept
  mass.belt_fraction: "base"
  # compound properties: kept
  tread.rubber_modulus: "base"
  tread.net_to_gross: "base"
  tread.rubber_loss_factor: "base"
  tread.compression_progression: "base"
  operating.nominal_pressure: "p_t"
  operating.nominal_load: "Fn_t"
  # modal data: the sets' pressures follow the nominal pressure ratio; every mode is the belt
  # on its sidewall foundation, f ~ sqrt(stiffness / mass) (the belt fraction of the mass is
  # kept, so the belt mass ratio is m_r); damping ratios are material properties: kept
  modal.pressure: "base * p_r"
  modal.in_plane_rotation.frequency: "base * sqrt(cx_r / m_r)"
  modal.in_plane_translation.frequency: "base * sqrt(cs_r / m_r)"
  modal.out_of_plane_translation.frequency: "base * sqrt(cy_r / m_r)"
  modal.out_of_plane_rotation.frequency: "base * sqrt(cy_r / m_r)"
  modal.in_plane_bending_*.frequency: "base * sqrt(cs_r / m_r)"
  modal.out_of_plane_bending_*.frequency: "base * sqrt(cy_r / m_r)"
  modal.*.frequency: "base * sqrt(cs_r / m_r)"
  modal.*.damping_ratio: "base"
  # static data: the sets' pressures follow the nominal pressure ratio. Force-deflection curves
  # keep their shape over the relative deflection d/H: deflections scale with H, and the force
  # at the same relative deflection is stiffness times deflection, base * cs_r * H_r. Cleat
  # geometry, camber angles and rolling speeds are test conditions: kept
  static.pressure: "base * p_r"
  static.flat.deflection: "base * H_r"
  static.flat.fz: "base * cs_r * H_r"
  static.cleat_transversal.deflection: "base * H_r"
  static.cleat_transversal.fz: "base * cs_r * H_r"
  static.cleat_longitudinal.deflection: "base * H_r"
  static.cleat_longitudinal.fz: "base * cs_r * H_r"
  static.camber_flat.deflection: "base * H_r"
  static.camber_flat.fz: "base * cs_r * H_r"
  static.camber_cleat.deflection: "base * H_r"
  static.camber_cleat.fz: "base * cs_r * H_r"
  static.rolling.deflection: "base * H_r"
  static.rolling.fz: "base * cs_r * H_r"
  static.lateral_stiffness: "base * cy_r"
  static.longitudinal_stiffness: "base * cx_r"
  # torsional stiffness of the footprint: tangential stiffness times the footprint length squared
  static.torsional_stiffness: "base * cx_r * fl_r^2"
  static.footprint.length: "base * fl_r"
  static.footprint.width: "base * W_r"
