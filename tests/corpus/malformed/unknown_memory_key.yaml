memories:
  a: {type: double, intial: 0}
