logs:
  - file: good.csv
    added_mass: -1.5
