# Table V truth for the drop tests (zeta 0.13 gives damping 2*0.13*sqrt(k*mass)).
k: 985
precompression: 0.025
mass: 8.6
zeta: 0.13
friction: 2.0
