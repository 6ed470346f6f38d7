# expect: no directory '/nonexistent/dir/my_model.so'
# at: 4:11
hempdem: 1
plugins: [/nonexistent/dir/my_model.so]
solver: {duration: 1 s}
machine: {plugin: scene}
