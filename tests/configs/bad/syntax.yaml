# expect: YAML syntax
# at: 6:7
hempdem: 1
materials:
  grain: {density: 1480 kg/m^3, kn: 5e4
solver: {duration: 0.01 s}
machine: {plugin: scene}
