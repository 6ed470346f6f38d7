# expect: no machine named 'shearbox'
# at: 4:19
hempdem: 1
machine: {plugin: shearbox}
solver: {duration: 0.01 s}
