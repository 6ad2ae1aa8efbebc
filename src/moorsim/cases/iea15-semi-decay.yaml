# The IEA 15 MW UMaine VolturnUS-S semi-submersible on its three catenary chains, pitch
# free decay from 5 deg. Hydrodynamics: the platform's own WAMIT files (data/iea15-semi,
# IEA-15-240-RWT, Apache-2.0). Mooring: the public MoorDyn input of the same model
# (IEA-15-240-RWT-UMaineSemi_MoorDyn.dat): three lines of 850 m, volume-equivalent
# diameter 0.333 m, 685 kg/m, EA 3.27e9 N, anchors at 837.6 m radius in 200 m of water,
# fairleads at 58 m radius, 14 m below the surface.
# Mass properties of the whole floating system (hull with ballast 17 854 t, tower 1 263 t,
# RNA 991 t: Allen et al. 2020, NREL/TP-5000-76773): 20 093 t; the system's centre of
# gravity (-2.3 m) and its inertias about it are ESTIMATED here from the component masses
# and positions (the report's hull inertias 1.251e10 kg m^2 (roll, pitch) and 2.367e10
# (yaw) about the hull CG at -14.94 m, the tower as a uniform 15-145 m rod, the RNA at
# 150 m); no viscous damping (the OpenFAST model adds quadratic drag in HydroDyn).
kind: vessel
name: iea15-semi-decay
description: IEA 15 MW VolturnUS-S semi on its three catenaries, pitch decay from 5 deg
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
simulation:
  t_end_s: 300.0
  output_step_s: 0.1
  initial: {dpitch_deg: 5.0}
