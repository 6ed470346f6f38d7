# expect: 3
# at: 5:12
hempdem: 1
solver:
  gravity: [0, -9.81]
  duration: 0.01 s
machine: {plugin: scene}
