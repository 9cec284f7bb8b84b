# A cleat run as a scenario (ftire-sim run, docs/ftire-tread.md "Scenarios"): the default tire
# starts in static equilibrium with its axle at 300 mm (about 4.3 kN), then rolls at 30 km/h
# (8.333 m/s) over a 20 mm wide, 10 mm high rectangular cleat 0.5 m ahead, at the spin of a
# 308.5 mm rolling radius (the model's free-rolling radius at this load); the pressure drops
# from 2.5 to 2.0 bar over 10 ms at t = 0.10 s (a slow puncture made fast).
road: "20x10:x=0.5m"
duration: 0.15 s
step: 0.5 ms
start: static
pressure: {time: [0, 0.10, 0.11], value: [2.5 bar, 2.5 bar, 2.0 bar]}
rim:
  time: [0, 0.15]
  x: [0, 1.25]
  z: [0.300, 0.300]
  spin_rate: [27.01, 27.01]
outputs: [x, fx, fz, my, elements_in_contact, pressure]
