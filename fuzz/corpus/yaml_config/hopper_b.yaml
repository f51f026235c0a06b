k: 985
M_Fr: 7.9
added_mass: 1.5
pitch: 0.005
