logs:
  - {file: drop_00.csv, added_mass: 0}
  - {file: drop_00.csv, added_mass: 1.5}
