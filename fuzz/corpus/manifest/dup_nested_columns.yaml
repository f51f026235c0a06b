columns: {t: time, t: t}
logs:
  - {file: drop_00.csv, added_mass: 0}
