memories:
  v: {type: vector, initial: [1, 2]}
codelets:
  sink:
    type: test.sink
    inputs: {in: v}
