# Tire design: 315/80 R22.5 156/150L, radial truck/bus tire (format: docs/tire-design.md).
# Values are typical published ranges or derived from them; every value says which. Nominal
# geometry from the size (ETRTO / ISO 4000-1 rules): S_N = 315 mm, H = 0.80 S_N = 252 mm,
# d = 22.5 in = 571.5 mm, D = d + 2 H = 1075.5 mm.
description: generic 315/80 R22.5 156/150L steer-axle tire built from the truck_bus template
size: "315/80 R22.5 156/150L"    # the designation: LI 156 = 4000 kg single, 150 = 3350 kg dual, L = 120 km/h
template: truck_bus              # templates/truck_bus.yaml

variables:                       # values for the template's variables (others: template defaults)
  n_bead: "2290 1/m"             # derived: 60 wires (hexagonal core of 1.55 mm wire, assumed) / 26.2 mm bead region
  h_bead: "7.6 mm"               # derived: core cross-section 200 mm^2 (60 wires with insulation, assumed) / 26.2 mm
  h_apex: "11.5 mm"              # derived: apex area in the bead region 300 mm^2 (assumed) / 26.2 mm
  h_apex_lower: "2.4 mm"         # derived: apex tip area 120 mm^2 (assumed) / 49.3 mm lower-sidewall length
  A_carc: "0.649 mm^2"           # steel cord 3+9+15x0.175: area 0.649 mm^2 (derived from 27 filaments of 0.175 mm)
  d_carc: "0.6 1/mm"             # carcass end count; typical 0.5-0.7 /mm
  h_carc: "2.2 mm"               # carcass ply gauge; typical 1.8-2.5 mm
  ang_b1: "60 deg"               # transition belt angle; typical 50-65 deg
  ang_work: "20 deg"             # working belt angle; typical 18-22 deg
  ang_prot: "20 deg"             # protector belt angle; typical 18-25 deg
  h_base: "3.0 mm"               # tread base; typical 2-4 mm
  h_sw: "4.5 mm"                 # sidewall rubber at the section width; typical 3.5-6 mm

cross_section:
  # Carcass reference line (middle of the steel carcass ply), unloaded and uninflated, one
  # half, bead to centre plane, (r, y) [m]. Derived by the arc construction of
  # docs/tire-design.md: crown arc R 1000 mm to y = 115 mm, shoulder arc R 35 mm, upper
  # sidewall arc R 345 mm to the maximum width, a cubic (Hermite) lower sidewall into the bead
  # at 25 deg from radial. Targets: zenith r = D/2 - 29.3 mm (12.3 mm plies and rubber plus
  # 17 mm tread outside the line) = 508.45 mm; maximum width y = S_N/2 - 5.6 mm (sidewall
  # outside the line) = 151.9 mm at r = d/2 + 0.48 H = 406.7 mm (assumed: radial tires are
  # widest near mid-height); bead point r = bead seat + 12 mm (assumed: beside the centre of
  # the 15 mm tall core), y = rim half width 114.3 mm - 17.3 mm (chafer, chipper, turn-up,
  # core; assumed) = 97 mm.
  points:
    - [0.2978, 0.0970]   # bead (derived, see above)
    - [0.3246, 0.1128]   # above the rim flange (derived: Hermite u = 0.75)
    - [0.3508, 0.1309]   # lower sidewall (derived: Hermite u = 0.5)
    - [0.3777, 0.1457]   # lower sidewall (derived: Hermite u = 0.25)
    - [0.4067, 0.1519]   # maximum width (derived target)
    - [0.4404, 0.1502]   # upper sidewall arc (derived)
    - [0.4739, 0.1453]   # shoulder arc start (derived)
    - [0.4928, 0.1347]   # shoulder arc (derived)
    - [0.5018, 0.1150]   # crown arc end (derived)
    - [0.5068, 0.0575]   # crown arc (derived)
    - [0.5084, 0.0000]   # zenith on the centre plane (derived target)
  regions:                       # arc length from the bead [m] where each region ends (belt_zenith: the centre)
    bead: 0.0262                 # derived: r = bead seat + flange height + 22 mm (the bead above the short 15 deg rim flange, assumed)
    lower_sidewall: 0.0755       # derived: r = d/2 + 0.3 H (apex tip height, assumed)
    sidewall: 0.1362             # derived: r = maximum-width radius + 0.05 H
    upper_sidewall: 0.2132       # derived: middle of the shoulder arc
    shoulder: 0.2299             # derived: y = 120 mm, edge of the working belts (0.76 S_N wide, assumed)
    belt_edge: 0.2504            # derived: y = 100 mm, edge of the narrower protector belt (assumed)

tread:
  width: "260 mm"                # tread width; typical 0.8-0.85 S_N for steer tires of this size
  depth:                         # new tread groove depth over |y|
    y: ["0 mm", "100 mm", "130 mm"]          # lateral positions: centre, shoulder rib, tread edge
    depth: ["17 mm", "17 mm", "15 mm"]       # new steer tires 15-18 mm (assumed); shoulder 2 mm less (assumed)
  net_to_gross: 0.75             # rib (steer) pattern; typical 0.72-0.8
  rubber_modulus: "5 MPa"        # NR truck tread modulus; typical 4-7 MPa (= template E_tr)
  rubber_density: "1130 kg/m^3"  # tread compound density; typical 1.10-1.16 g/cm3 (= template rho_tr)
  loss_factor: 0.15              # NR tread tan delta near 10 Hz, room temperature; typical 0.1-0.2
  # cap_base_height not given: derived from the belt_zenith layer list (the tread base, 3.0 mm)

rim:
  designation: 9.00x22.5         # the measuring rim of 315/80 R22.5 (15 deg drop-centre)
  bead_seat_diameter: "571.5 mm" # specified diameter of a 22.5 in 15 deg drop-centre rim (assumed = 22.5 in)
  width: "228.6 mm"              # 9.00 in between the flanges (derived from the designation)
  flange_height: "12.7 mm"       # 15 deg drop-centre rim flange, 0.5 in (assumed)

operating:
  pressure: "8.5 bar"            # nominal inflation (gauge) pressure
  load: "31381 N"                # derived: 80 % of the LI 156 capacity 4000 kg = 3200 kg x 9.81 m/s^2

mesh:
  n_circ: 144                    # nodes around: 2.5 deg, 23.6 mm at the tread (the passenger designs' 72 give 27.6 mm);
                                 # with 72 the 20 mm calc cleat falls between the tread nodes (12 mm from the nearest)
  n_mer: 29                      # nodes bead to bead: 144 x 29 = 4176 shell nodes; at 27 the rows of
                                 # fetire/mesh.h leave the crown 4 segments of 50 mm, whose tread nodes
                                 # (13 mm from the centre row) miss the 20 mm longitudinal calc cleat
  tread_nodes_per_quad: 4        # the seed's default (Fig. 18)
