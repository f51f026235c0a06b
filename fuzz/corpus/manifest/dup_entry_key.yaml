logs:
  - {file: a.csv, added_mass: 0, added_mass: 1}
