# A small design sweep to start from (docs/sweep.md has every key): three spring stiffnesses of the
# initial hopper, each with its neutral touchdown angle and the area of its sampled reachable region.
preset: initial
vary:
  k: [1500, 2000, 2500]
metrics: [neutral_alpha_td, family_area]
