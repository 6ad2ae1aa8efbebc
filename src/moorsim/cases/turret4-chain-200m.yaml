# Four-line chain turret mooring in 200 m of water: the turret 100 m ahead of the CG
# carries four R4 studless chains (120 mm) at 45/135/225/315 deg on a 7 m radius, free to
# turn on its bearing, so the vessel weathervanes into the steady load.
kind: mooring
name: turret4-chain-200m
description: Four-line chain turret mooring (free turret), 200 m depth, current + wind + drift
source: moorsim example; line properties from diameter
depth_m: 200.0
line_types:
  chain120: {material: chain, diameter_m: 0.12, grade: R4}
turret: {x_m: 100.0, y_m: 0.0, locked: false,  # inertia and bearing damping illustrative
         inertia_kgm2: 5.0e7, damping_Nmsprad: 1.0e8}
lines:
  - {name: T1, type: chain120, length_m: 850.0, anchor_m: [665.685, 565.685, -200.0], fairlead_m: [4.9497, 4.9497, -10.0]}
  - {name: T2, type: chain120, length_m: 850.0, anchor_m: [-465.685, 565.685, -200.0], fairlead_m: [-4.9497, 4.9497, -10.0]}
  - {name: T3, type: chain120, length_m: 850.0, anchor_m: [-465.685, -565.685, -200.0], fairlead_m: [-4.9497, -4.9497, -10.0]}
  - {name: T4, type: chain120, length_m: 850.0, anchor_m: [665.685, -565.685, -200.0], fairlead_m: [4.9497, -4.9497, -10.0]}
loads:                           # current, wind and mean drift, summed: 202.6 kN towards 9.5 deg
  - {name: current, force_N: 1.2e5, direction_deg: 0.0}
  - {name: wind, force_N: 5.0e4, direction_deg: 30.0}
  - {name: drift, force_N: 3.7446e4, direction_deg: 13.2}
hull:                            # for stability and simulate: an illustrative 250 m FPSO
  # (B 45 m, T 15 m, CB 0.85: 1.47e8 kg; yaw radius of gyration 0.25 L; sway and yaw added
  # masses from Clarke et al. (1983), surge 5 % of the mass; no damping given: zero)
  mass_kg: 1.47e8
  yaw_inertia_kgm2: 5.74e11
  added_mass_surge_kg: 7.35e6
  added_mass_sway_kg: 1.126e8
  added_inertia_yaw_kgm2: 3.81e11
