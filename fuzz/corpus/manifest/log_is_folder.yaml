logs:
  - {file: folder.csv, added_mass: 0}
