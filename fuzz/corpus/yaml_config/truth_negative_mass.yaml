k: 985
precompression: 0.025
mass: -8.6
