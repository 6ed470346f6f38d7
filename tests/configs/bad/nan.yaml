# expect: solver.duration
# at: 4:20
hempdem: 1
solver: {duration: .nan}
machine: {plugin: scene}
