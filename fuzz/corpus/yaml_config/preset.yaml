preset: new
k: 2500
M: 7.5
v_max: 1.2
