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
frequencies:  # 0.02 rad/s steps: the gap resonances beside the wall are narrow
  omega_min_radps: 0.02
  omega_max_radps: 1.2
  count: 60
headings_deg: [180.0, 135.0, 90.0]
retardation:
  t_max_s: 120.0  # K decays slowly beside the wall
  dt_s: 0.2
panels_per_wavelength: 8.0
quay:
  distance_m: 40.085  # B/2 + 16.5 m (OTC Fig. 5 ship-quay gap, low confidence)
  side: starboard
