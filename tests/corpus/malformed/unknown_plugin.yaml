name: plugin
plugins:
  - libno_such_plugin.so
