logs:
  - {file: good.csv, added_mass: 0.0}
  - {file: drop_missing.csv, added_mass: 1.5}
