# The SPM of Wang, Li, Li & Zhou (2007), "Nonlinear coupled analysis of a single point
# mooring system", J. Ocean Univ. China 6(3):310-314 (seed 001), in the time domain:
# the 289 m tanker (hydro case wang2007-tanker: moorsim's parametric hull, solved by
# Capytaine on the first load, then cached) on the two-segment buoyed line of
# wang2007-spm-buoy-line (EA FITTED there on Table 3 case A), load case A: API wind
# 20 m/s, JONSWAP Hs 5.2 m, Tp 10 s, gamma 2.2, current 1.2 m/s, all towards +x (the
# line runs astern to the anchor), 1800 s as the paper's dynamic run.
# ESTIMATED (not in the paper): the wind areas (OCIMF loaded VLCC coefficients scaled to
# A_F 1100 m^2, A_L 3900 m^2 for a 289 m tanker with 10.5 m freeboard), the current
# model (Leite et al. 1998 with the Table 1 wetted area and C_Y 0.6), the radii of
# gyration from Table 1's inertia, the roll restoring (GM 3.83 m); no viscous roll
# damping is given: 3 % of critical roll damping is assumed as a linear term.
kind: vessel
name: wang2007-spm-waves
description: Wang et al. 2007 SPM tanker on the buoyed line in wind, waves and current
source: Wang et al. 2007 (Tables 1-2, section 3); wind areas, current model, roll damping estimated
hydro:
  database: data/wang2007-tanker.nc   # the hydro case wang2007-tanker, solved (moorsim hydro)
  kernel_t_max_s: 60.0
  kernel_dt_s: 0.2
  state_space_error: 0.05
body:
  mass_kg: 8.0583e+7              # Table 1 (printed 8058.3 t: a misplaced decimal)
  cog_m: [2.0, 0.0, 0.2]
  inertia_kgm2: [1.62e+10, 5.0e+11, 5.04e+11]
  hydrostatics:                   # ESTIMATED: rho g V GM, GM = 3.83 m from Table 1's CoB
    roll: 3.03e+9                 # (5.82 m below the waterline) and CoG (0.2 m above)
                                  # with the parametric hull's waterplane (BM 9.85 m)
  linear_damping:
    roll: 4.6e+8                  # ESTIMATED: 3 % of critical in roll
  length_m: 289.0
current:
  speed_mps: 1.2
  direction_deg: 0.0
current_model:
  model: leite1998
  length_m: 289.0
  beam_m: 35.0
  draft_m: 13.0
  block_coefficient: 0.598
  wetted_area_m2: 7936.53
  cross_flow_cy: 0.6
wind:
  model: ocimf1977-loaded
  speed_mps: 20.0
  direction_deg: 0.0
  frontal_area_m2: 1100.0
  lateral_area_m2: 3900.0
  hull_length_m: 289.0
  spectrum: api
  height_m: 10.0
mooring:
  depth_m: 50.0
  line_types:
    seg-seabed: {material: custom, diameter_m: 0.10, mass_kgpm: 40.0, ea_N: 5.1216e7, mbl_N: 5.0e6}
    seg-vessel: {material: custom, diameter_m: 0.08, mass_kgpm: 6.0, ea_N: 5.1216e7, mbl_N: 5.0e6}
  lines:
    - name: SPM line
      segments:
        - {type: seg-seabed, length_m: 72.0}
        - {type: seg-vessel, length_m: 90.0}
      connectors:
        - {mass_kg: 1500.0, volume_m3: 3.5}
      anchor_m: [-300.0, 0.0, -50.0]
      fairlead_m: [-150.0, 0.0, 8.0]
waves:
  spectrum: jonswap
  hs_m: 5.2
  tp_s: 10.0
  gamma: 2.2
  direction_deg: 0.0
  n_components: 200
  omega_range_radps: [0.3, 1.4]
  seed: 1
  ramp_s: 60.0
simulation:
  t_end_s: 1860.0
  output_step_s: 0.2
  statistics_skip_s: 60.0
