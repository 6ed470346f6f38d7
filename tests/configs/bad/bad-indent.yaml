# expect: YAML syntax
# at: 6:2
hempdem: 1
solver:
  duration: 0.01 s
 gravity: [0, 0, -9.81]
machine: {plugin: scene}
