name: plugin
plugins: [not_a_library.so]
