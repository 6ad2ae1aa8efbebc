# The IEA 15 MW UMaine VolturnUS-S semi-submersible on its three catenary chains in a
# JONSWAP sea from ahead (Hs 6 m, Tp 10 s, DNV gamma), 3 hours, state-space radiation.
# Everything else as iea15-semi-decay (see its comments for the sources and what is
# ESTIMATED). No viscous damping: the slow surge, sway and yaw modes are nearly undamped.
kind: vessel
name: iea15-semi-jonswap
description: IEA 15 MW VolturnUS-S semi on its three catenaries in a 3-hour JONSWAP sea
source: IEA-15-240-RWT (WAMIT, MoorDyn inputs); Allen et al. 2020; inertias estimated
hydro:
  wamit: data/iea15-semi/IEA-15-240-RWT-UMaineSemi
  rho_kgpm3: 1025.0
  g_mps2: 9.80665
  ulen_m: 1.0
  water_depth_m: 200.0
  kernel_t_max_s: 60.0
  kernel_dt_s: 0.05
body:
  mass_kg: 2.0093e+7
  cog_m: [0.0, 0.0, -2.3]
  inertia_kgm2: [4.45e+10, 4.45e+10, 2.40e+10]
  hydrostatics:                # the .hst (CG at the origin) plus -m g z_G in roll and pitch
    heave: 4.45344e+6
    roll: 2.64692e+9
    pitch: 2.64668e+9
  length_m: 100.0
mooring:
  depth_m: 200.0
  line_types:
    main: {material: custom, diameter_m: 0.333, mass_kgpm: 685.0, ea_N: 3.27e+9, mbl_N: 2.2e+7}
  lines:
    - {name: L1, type: main, length_m: 850.0, anchor_m: [-837.6, 0.0, -200.0], fairlead_m: [-58.0, 0.0, -14.0]}
    - {name: L2, type: main, length_m: 850.0, anchor_m: [418.8, 725.383, -200.0], fairlead_m: [29.0, 50.229, -14.0]}
    - {name: L3, type: main, length_m: 850.0, anchor_m: [418.8, -725.383, -200.0], fairlead_m: [29.0, -50.229, -14.0]}
waves:
  spectrum: jonswap
  hs_m: 6.0
  tp_s: 10.0
  direction_deg: 0.0
  n_components: 300
  omega_range_radps: [0.25, 3.0]
  seed: 1
  ramp_s: 60.0
  point_m: [0.0, 0.0]
simulation:
  t_end_s: 10860.0
  output_step_s: 0.2
  statistics_skip_s: 60.0
