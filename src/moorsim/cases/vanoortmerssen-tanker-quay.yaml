kind: hydro
name: vanoortmerssen-tanker-quay
description: >-
  The 200 000 dwt tanker of van Oortmerssen (1976, 1977) in water 1.2 times its draft,
  beside a vertical quay 16.5 m from its side (image method).
source: >-
  van Oortmerssen 1977 OTC 2882 Table I (displacement 235 000 m^3, GM 5.78 m) and 1976
  thesis (water depth 1.2 T). LOW CONFIDENCE: L 310 m, B 47.17 m, T 18.9 m, C_B 0.85 are
  the usual NSMB values, not in the seeds (shared/data/vanoortmerssen/tanker_data.json);
  the hull form is moorsim's parametric ship, not the model's lines.
water_depth_m: 22.68
hull:
  shape: ship
  length_m: 310.0
  beam_m: 47.17
  draft_m: 18.9
  block_coefficient: 0.85
frequencies:
  # 0.02 rad/s steps, 0.005 through the gap resonances at 0.2-0.4 rad/s (sharp beside the
  # wall); 90 frequencies, about 20 min on 2 cores
  values_radps: [
    0.02, 0.04, 0.06, 0.08, 0.1, 0.12, 0.14, 0.16, 0.18, 0.2,
    0.205, 0.21, 0.215, 0.22, 0.225, 0.23, 0.235, 0.24, 0.245, 0.25, 0.255, 0.26,
    0.265, 0.27, 0.275, 0.28, 0.285, 0.29, 0.295, 0.3, 0.305, 0.31, 0.315, 0.32,
    0.325, 0.33, 0.335, 0.34, 0.345, 0.35, 0.355, 0.36, 0.365, 0.37, 0.375, 0.38,
    0.385, 0.39, 0.395, 0.4,
    0.42, 0.44, 0.46, 0.48, 0.5, 0.52, 0.54, 0.56, 0.58, 0.6, 0.62, 0.64,
    0.66, 0.68, 0.7, 0.72, 0.74, 0.76, 0.78, 0.8, 0.82, 0.84, 0.86, 0.88,
    0.9, 0.92, 0.94, 0.96, 0.98, 1, 1.02, 1.04, 1.06, 1.08, 1.1, 1.12,
    1.14, 1.16, 1.18, 1.2]
headings_deg: [180.0, 135.0, 90.0]
retardation:
  t_max_s: 300.0  # K rings for minutes beside the wall (the gap resonances)
  dt_s: 0.2
panels_per_wavelength: 8.0
quay:
  distance_m: 40.085  # B/2 + 16.5 m (OTC Fig. 5 ship-quay gap, low confidence)
  side: starboard
