kind: hydro
name: vanoortmerssen-tanker-shallow
description: >-
  The 200 000 dwt tanker of van Oortmerssen (1976, 1977) in water 1.2 times its draft,
  open water: the panel-method database behind his retardation functions K11-K55.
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
  omega_min_radps: 0.05
  omega_max_radps: 1.2
  count: 24
headings_deg: [180.0, 135.0, 90.0]
retardation:
  t_max_s: 60.0
  dt_s: 0.2
panels_per_wavelength: 8.0
