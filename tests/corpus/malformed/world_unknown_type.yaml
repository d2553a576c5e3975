world:
  type: test_wrld
