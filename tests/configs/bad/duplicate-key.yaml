# expect: duplicate key 'solver'
# at: 5:1
hempdem: 1
solver: {duration: 0.01 s}
solver: {duration: 0.02 s}
machine: {plugin: scene}
