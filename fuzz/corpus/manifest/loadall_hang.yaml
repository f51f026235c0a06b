, a$ded_mass: 0}
  - {file1.5}
