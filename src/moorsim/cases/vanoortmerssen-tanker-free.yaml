# The 200 000 dwt tanker of van Oortmerssen (1976, 1977; seeds 003/004) free floating in
# water 1.2 times its draft, in its panel-method database (the hydro case
# vanoortmerssen-tanker-shallow, bundled solved with its drift: see
# vanoortmerssen-tanker-jetty), in an irregular head sea, first order only (free
# floating, nothing holds it against the mean drift: waves.drift none).
# Displacement 235 000 m^3 and GM 5.78 m are the OTC 2882 Table I values; the radii of
# gyration (0.35 B in roll, 0.25 L in pitch and yaw) are ESTIMATED (not in the seeds);
# the roll restoring is rho g V GM (the database's is the buoyancy part about its
# reference point); pitch keeps the database's. The sea: the thesis's irregular tests had
# Hs 2.6 m and a mean period of 8.9 s; a Pierson-Moskowitz spectrum with T1 = 8.9 s has
# Tp = 8.9 / 0.772 = 11.5 s (the thesis's own 15-component discretisation belongs to the
# moorings-in-waves issue). Extra roll damping (van Oortmerssen's "extra roll damping"
# runs) is not given in the OCR: none here.
kind: vessel
name: vanoortmerssen-tanker-free
description: van Oortmerssen's 200 000 dwt tanker free floating in shallow water, head sea
source: van Oortmerssen 1976/1977 (seeds 003/004), Table I; radii of gyration estimated
hydro:
  database: data/vanoortmerssen-tanker-shallow.nc   # the hydro case, solved (with drift)
  kernel_t_max_s: 60.0
  kernel_dt_s: 0.2
  state_space_error: 0.05
body:
  displaced_volume_m3: 235000.0   # free floating: mass = rho V (Table I)
  radii_of_gyration_m: [16.5, 77.5, 77.5]
  hydrostatics:
    roll: 1.3660e+10
  length_m: 310.0
waves:
  spectrum: pierson-moskowitz
  hs_m: 2.6
  tp_s: 11.5
  direction_deg: 180.0
  n_components: 200
  omega_range_radps: [0.3, 1.2]
  seed: 1
  ramp_s: 60.0
  drift: none                     # free floating: the mean drift has no equilibrium
simulation:
  t_end_s: 1800.0
  output_step_s: 0.2
  statistics_skip_s: 60.0
