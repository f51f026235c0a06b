logs:
  - {file: good.csv, added_mass: 0.0}
  - {file: nan.csv, added_mass: 1.5}
