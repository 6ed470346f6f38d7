# expect: nothing ends this run
# at: 5:10
hempdem: 1
solver: {timestep: 1e-6 s}
machine: {plugin: scene}
