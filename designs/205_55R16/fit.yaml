# Fit plan for the SYNTHETIC cleat tests in measurements/ (docs/ftire-fit.md):
#   ftire-fit designs/205_55R16/measurements/start.yaml --plan designs/205_55R16/fit.yaml \
#     --measurements designs/205_55R16/measurements/*.tdx -o fitted.yaml
# The in-plane modes dominate Fx and Fz after a transversal cleat: first their frequencies (two
# starts, to see whether the cost has other minima), then frequencies and damping ratios together.
fit_plan: 1
# The simulation runs at start.yaml's discretization (100 segments, 10 lines, 2 mm, 8 contact
# subpoints: the cleat edges integrated over each element's strip, docs/ftire-tread.md) and at
simulation:
  step: 0.5 ms            # the measurements were simulated at 0.25 ms and 150 / 10 / 1 mm
# Every candidate preprocessed from its own ring estimates, as a data file is: its static unknowns
# are ill-conditioned, and a warm start from the stage's start point ends on other internal data
# than the candidate's basic data on its own (docs/ftire-fit.md "Accuracy"); 1e-3 so that
# neighbouring candidates end close enough together for the finite differences.
preprocess_start: cold
preprocess_tolerance: 1e-3
nuisance: offset_drift    # per test and channel, removed exactly in every evaluation
finite_difference_step: 0.01   # of ln(value): 1 %, well above the preprocessing's noise
channels: {fx: 1, fz: 1}
window: {from: -20 ms, to: 110 ms}   # around the cleat passage (t = LEADIN / LONGVEL)
tests:
  c20x20a30_v40_f4000.tdx: {channels: {fx: 1, fy: 0.5, fz: 1}}   # the oblique cleat also excites Fy
stages:
  - name: in-plane frequencies
    optimizer: ceres_lm
    max_evaluations: 60
    multi_start: 2
    parameters:
      - key: modal[0].modes.in_plane_rotation.frequency
        bounds: [32 Hz, 50 Hz]
      - key: modal[0].modes.in_plane_translation.frequency
        bounds: [64 Hz, 95 Hz]
  - name: in-plane frequencies and damping
    optimizer: ceres_lm
    max_evaluations: 80
    parameters:
      - key: modal[0].modes.in_plane_rotation.frequency
        bounds: [32 Hz, 50 Hz]
      - key: modal[0].modes.in_plane_translation.frequency
        bounds: [64 Hz, 95 Hz]
      - key: modal[0].modes.in_plane_rotation.damping_ratio
        bounds: [0.02, 0.15]
      - key: modal[0].modes.in_plane_translation.damping_ratio
        bounds: [0.02, 0.15]
