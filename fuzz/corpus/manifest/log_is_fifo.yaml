logs:
  - {file: drop_00.csv, added_mass: 0}
  - {file: pipe.csv, added_mass: 1}
