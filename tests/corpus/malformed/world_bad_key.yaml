world:
  type: test_world
  sise: 4
