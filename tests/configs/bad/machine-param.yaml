# expect: unknown key 'wals'; did you mean 'walls'?
# at: 8:5
hempdem: 1
solver: {duration: 0.01 s}
machine:
  plugin: scene
  params:
    wals: []
