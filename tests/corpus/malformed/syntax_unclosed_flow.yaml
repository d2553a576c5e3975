name: broken
memories:
  a: {type: double, initial: [1, 2}
codelets: {}
