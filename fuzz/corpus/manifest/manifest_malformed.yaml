logs: [{file: good.csv, added_mass: 0.0}
