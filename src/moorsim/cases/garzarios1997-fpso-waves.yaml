# The turret-moored FPSO of Garza-Rios & Bernitsas (1997) (bundled turret case
# garzarios1997-fpso: 1000 m, four legs at 90 deg, P_H 1 % ABS, turret 0.40 L ahead, 2 kn
# current, the paper's Fig. 6 region III, Hopf) in waves: the 6-DOF Cummins time domain
# with the tanker's panel database (hydro case garzarios1997-tanker, solved and bundled).
# Everything but the sea comes from the turret case: the hull mass and yaw gyradius, the
# Leite et al. (1998) current model with its C_Y, lever and wetted area, the legs (line
# type, 5 h long) anchored where the turret case anchors them for their pretension
# (tests/verification/test_fpso_waves.py checks the lines against it:
# moorsim.io.turret_vessel.leg_overrides gives them for any turret case).
# The turret is LOCKED here: the fairleads are fixed on the hull at the turret (the
# vessel kind has no turret bearing); the free turret of the slow-motion case turns on a
# bearing with 1e9 N m s/rad of damping, and the legs' own moment about the turret axis
# is about 4 r P_H = 2.3e6 N m/rad, some 3 % of the current's yaw stiffness about the
# turret (see the test), so locking it changes the slow yaw little.
# Radiation by the direct convolution: the state-space fit of this coarse database (40-50 %
# of the horizontal radiation damping lies above its 1.4 rad/s) makes the aligned
# equilibrium a saddle (real unstable roots, yaw 3.9e-3 1/s) that neither the convolution
# runs nor the slow-motion model show.
# ASSUMED (beside the turret case's): roll damping 3 % of critical (GM 10.6 m with the CG
# at the centre of buoyancy, as the database), radii of gyration 15.1, 64.85, 64.85 m.
kind: vessel
name: garzarios1997-fpso-waves
description: Garza-Rios & Bernitsas 1997 FPSO on its (locked) turret in current and waves
source: >-
  Garza-Rios & Bernitsas 1997 (turret case garzarios1997-fpso) with the panel database of
  moorsim's parametric hull (LOW CONFIDENCE for the shape); roll damping estimated
hydro:
  database: data/garzarios1997-tanker.nc   # the hydro case garzarios1997-tanker, solved
  kernel_t_max_s: 60.0
  kernel_dt_s: 0.2
  state_space_error: 0.05
body:
  mass_kg: 153.74e+6
  cog_m: [0.0, 0.0, -7.99]        # the database's centre of mass (its centre of buoyancy)
  radii_of_gyration_m: [15.1, 64.85, 64.85]
  linear_damping:
    roll: 1.6e+9                  # ESTIMATED: 3 % of critical in roll
  length_m: 259.4
current:
  speed_kn: 2.0
  direction_deg: 180.0
current_model:
  model: leite1998
  length_m: 259.4
  beam_m: 43.1
  draft_m: 16.13
  block_coefficient: 0.83
  wetted_area_m2: 16393.0
  cross_flow_cy: 0.754
  cross_flow_lever_L: 0.05
mooring:
  depth_m: 1000.0
  trim: true
  line_types:
    leg: {material: custom, diameter_m: 0.1, mass_kgpm: 162.027479334491, ea_N: 1.0e+10,
          mbl_N: 5.159e+6}
  lines:                          # fairleads: the turret (103.76 m ahead) + its circle
    - {name: leg1, type: leg, length_m: 5000.0, anchor_m: [3026.60949588, 2922.84949588, -1000.0],
       fairlead_m: [111.71495129, 7.95495129, -16.13]}
    - {name: leg2, type: leg, length_m: 5000.0, anchor_m: [-2819.08949588, 2922.84949588, -1000.0],
       fairlead_m: [95.80504871, 7.95495129, -16.13]}
    - {name: leg3, type: leg, length_m: 5000.0, anchor_m: [-2819.08949588, -2922.84949588, -1000.0],
       fairlead_m: [95.80504871, -7.95495129, -16.13]}
    - {name: leg4, type: leg, length_m: 5000.0, anchor_m: [3026.60949588, -2922.84949588, -1000.0],
       fairlead_m: [111.71495129, -7.95495129, -16.13]}
waves:
  spectrum: jonswap
  hs_m: 2.0                       # a moderate sea: the slow-motion model puts the
  tp_s: 10.0                      # case (P_H 1 %) in region III, P_H 5 % in region I
  gamma: 3.3
  direction_deg: 180.0            # head seas, with the current
  n_components: 60
  omega_range_radps: [0.3, 1.4]
  seed: 1
  ramp_s: 100.0
  drift: mean
radiation: convolution
simulation:
  t_end_s: 6000.0
  output_step_s: 2.0
  time_step_s: 0.5
  method: RK4
  statistics_skip_s: 200.0
