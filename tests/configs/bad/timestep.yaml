# expect: expected auto or a positive time
# at: 4:20
hempdem: 1
solver: {timestep: 5 mm, duration: 0.01 s}
machine: {plugin: scene}
