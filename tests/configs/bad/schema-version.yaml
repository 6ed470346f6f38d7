# expect: this hempdem (0.1.0) reads version 1
# at: 3:10
hempdem: 2
solver: {duration: 0.01 s}
machine: {plugin: scene}
