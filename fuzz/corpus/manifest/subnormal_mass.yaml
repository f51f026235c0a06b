logs:
  - {file: drop_00.csv, added_mass: 1e-320}
