# expect: unknown quantity 'energy.kinetik': did you mean 'energy.kinetic'?
# at: 7:26
hempdem: 1
solver: {duration: 0.01 s, timestep: 1e-6 s}
machine: {plugin: scene}
histories:
  - {name: ek, quantity: energy.kinetik}
