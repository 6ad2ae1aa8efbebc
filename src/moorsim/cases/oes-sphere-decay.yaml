# The IEA OES Task 10 floating sphere (Wendt et al. 2017, "International Energy Agency
# Ocean Energy Systems Task 10 wave energy converter modeling verification and
# validation", https://www.osti.gov/biblio/1401957): radius 5 m, half submerged, mass
# 261.8e3 kg, heave only, water density 1000 kg/m^3, g 9.81 m/s^2; free decay from a 1 m
# heave offset. WAMIT data: data/oes-sphere (WEC-Sim, Apache-2.0; see SOURCE.md there).
kind: vessel
name: oes-sphere-decay
description: OES Task 10 floating sphere, heave free decay from 1 m (Cummins, WAMIT data)
source: Wendt et al. 2017 (IEA OES Task 10); WAMIT files from WEC-Sim examples/BEMIO
hydro:
  wamit: data/oes-sphere/sphere
  rho_kgpm3: 1000.0
  g_mps2: 9.81
  ulen_m: 1.0
  kernel_t_max_s: 40.0
  kernel_dt_s: 0.02
  axisymmetric: true
body:
  mass_kg: 261.8e+3
  cog_m: [0.0, 0.0, -2.0]
  radii_of_gyration_m: [2.5, 2.5, 2.5]  # not used: heave only
  fixed: [surge, sway, roll, pitch, yaw]
  length_m: 10.0
simulation:
  t_end_s: 40.0
  output_step_s: 0.05
  initial: {dz_m: 1.0}
